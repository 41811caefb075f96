// detection_station_rms_mm: detection read as the thesis read it, off
// stills at the 0.2 m stations. At each station the last detection the
// controller holds, against where the target lies from the sensor then.
// Computed here from the run's own records, and on the groove, where every
// face finds the V, as small as the per-face detection error.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "sim/run/metrics.hpp"
#include "sim/run/records.hpp"
#include "sim/run/simulation.hpp"
#include "tests/run/short_run.hpp"

namespace rowsim::run {
namespace {

// The metric by its definition, from the face and station records [mm].
double stationDetectionRms_mm(const Simulation& sim) {
  double sum_mm2 = 0;
  int count = 0;
  for (const StationRow& st : *sim.stage().stations()) {
    const FaceRow* last = nullptr;
    for (const FaceRow& face : sim.faces()) {
      if (face.t_s <= st.t_s && face.found) last = &face;
    }
    if (last == nullptr) continue;
    const double error_mm = (last->detected_y_m + st.implement_offset_m) * 1e3;
    sum_mm2 += error_mm * error_mm;
    ++count;
  }
  return std::sqrt(sum_mm2 / count);
}

TEST(StationDetection, IsTheLastDetectionAtEachStationAgainstTheTargetThen) {
  for (const char* scenario :
       {"scenarios/field/line_marker_1.0.yaml", "scenarios/field/soybean_1.5.yaml"}) {
    Simulation sim(test::shippedScenario(scenario, {"tractor.run_length_m=6"}));
    test::runToEnd(sim);
    const nlohmann::json m = computeMetrics(sim);
    const double metric_mm = m["detection_station_rms_mm"].get<double>();
    // The same sums in another order: a few ulps of a value near 10 mm.
    EXPECT_NEAR(metric_mm, stationDetectionRms_mm(sim), 1e-9) << scenario;
    if (std::string(scenario).find("line_marker") != std::string::npos) {
      // Every face finds the groove to about 2 mm (detection_rms_mm), and
      // the sensor moves about 1 mm against the groove between two faces.
      EXPECT_LT(metric_mm, m["detection_rms_mm"].get<double>() + 2.0) << scenario;
    }
  }
}

}  // namespace
}  // namespace rowsim::run
