// The tractor's tyres stand on their contact patches (sim/world/
// tyre_footprint), not on points: on the 8 mm rough soil the tractor's
// offset must not jitter from station to station. Measured as the
// standard deviation of the change of the tractor offset between
// consecutive 0.2 m stations, which was 8.2 mm with one ray per wheel and
// must now be at most 3 mm (the driver's weave, a few millimetres per
// station, is inside that figure). Three field scenarios across the speeds
// and both targets, 10 m runs.

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "sim/run/records.hpp"
#include "sim/run/simulation.hpp"
#include "tests/run/short_run.hpp"

namespace rowsim::run {
namespace {

constexpr double kMaxStationJitter_m = 0.003;

double stationToStationSd_m(const std::vector<StationRow>& stations) {
  std::vector<double> change_m;
  for (std::size_t i = 1; i < stations.size(); ++i) {
    change_m.push_back(stations[i].tractor_offset_m - stations[i - 1].tractor_offset_m);
  }
  double mean = 0;
  for (const double c : change_m) mean += c / static_cast<double>(change_m.size());
  double variance = 0;
  for (const double c : change_m) variance += (c - mean) * (c - mean);
  return std::sqrt(variance / static_cast<double>(change_m.size() - 1));
}

TEST(TyreJitter, TheTractorOffsetChangesLittleFromStationToStationOnRoughSoil) {
  for (const std::string scenario : {"soybean_0.5", "line_marker_1.0", "soybean_1.5"}) {
    const scenario::Scenario s = test::shippedScenario(
        "scenarios/field/" + scenario + ".yaml", {"tractor.run_length_m=10", "field.length_m=20"});
    ASSERT_GT(s.field.roughness_rms_mm, 5.0) << scenario << ": the test needs rough soil";
    Simulation sim(s);
    test::runToEnd(sim);
    ASSERT_NE(sim.stage().stations(), nullptr);
    const std::vector<StationRow>& stations = *sim.stage().stations();
    ASSERT_EQ(stations.size(), 51u) << scenario;
    EXPECT_LE(stationToStationSd_m(stations), kMaxStationJitter_m) << scenario;
  }
}

}  // namespace
}  // namespace rowsim::run
