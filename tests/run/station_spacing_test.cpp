// The field run's stations (docs/architecture.md, "One step", 7.): one
// every sim.station_spacing_m (0.2 m, as the thesis read video stills) of
// travel over the measured run, each holding the offsets the run had at
// that travel. A 2 m line-marker run, traced every physics step.

#include <gtest/gtest.h>

#include <cstddef>
#include <vector>

#include "sim/run/records.hpp"
#include "sim/run/simulation.hpp"
#include "tests/run/short_run.hpp"

namespace rowsim::run {
namespace {

// Station positions are index x spacing; their offsets are interpolated
// between the two physics steps around the station, as done here from the
// trace: both differ from the test's arithmetic by rounding only.
constexpr double kRounding_m = 1e-9;

// Linear interpolation of `value` between the trace rows around distance d_m.
template <typename Value>
double atDistance(const std::vector<TraceRow>& trace, double d_m, Value value) {
  for (std::size_t i = 1; i < trace.size(); ++i) {
    if (trace[i].distance_m < d_m) continue;
    const TraceRow& a = trace[i - 1];
    const TraceRow& b = trace[i];
    const double span_m = b.distance_m - a.distance_m;
    const double f = span_m > 0 ? (d_m - a.distance_m) / span_m : 1.0;
    return value(a) + f * (value(b) - value(a));
  }
  ADD_FAILURE() << "the trace never reached " << d_m << " m";
  return 0;
}

TEST(Stations, OneEveryPointTwoMetresOfTravelWithTheRunsOffsets) {
  // Run-up 3 m + 2 m measured + 4 m for the tractor and the sensor's lead.
  const scenario::Scenario s =
      test::shippedScenario("scenarios/field/line_marker_1.0.yaml",
                            {"tractor.run_length_m=2", "field.length_m=9", "sim.trace_rate_hz=1000",
                             "sim.physics_rate_hz=1000"});
  ASSERT_EQ(s.sim.station_spacing_m, 0.2);
  Simulation sim(s);
  test::runToEnd(sim);

  ASSERT_NE(sim.stage().stations(), nullptr);  // a field stage records stations
  const std::vector<StationRow>& stations = *sim.stage().stations();
  // 0, 0.2, ..., 2.0 m: the measured run's ends and every 0.2 m between.
  ASSERT_EQ(stations.size(), 11u);
  for (std::size_t i = 0; i < stations.size(); ++i) {
    const StationRow& station = stations[i];
    EXPECT_NEAR(station.distance_m, static_cast<double>(i) * 0.2, kRounding_m) << "station " << i;
    EXPECT_NEAR(station.tractor_offset_m,
                atDistance(sim.trace(), station.distance_m,
                           [](const TraceRow& r) { return r.tractor_y_m - r.tractor_nominal_y_m; }),
                kRounding_m)
        << "station " << i;
    EXPECT_NEAR(station.implement_offset_m,
                atDistance(sim.trace(), station.distance_m,
                           [](const TraceRow& r) { return r.implement_y_m - r.target_y_m; }),
                kRounding_m)
        << "station " << i;
  }
}

// The trace's first row (t = 0) was recorded before any step had noted the
// tractor's pose: distance 0 and tractor y 0, where the next row had -3.019
// m and -0.057 m. It now holds the start pose: 3 m of run-up before the
// measured run, and offsets within a physics step's motion of row 1's.
TEST(Trace, TheFirstRowHoldsTheStartPose) {
  const scenario::Scenario s = test::shippedScenario(
      "scenarios/field/line_marker_1.0.yaml", {"tractor.run_length_m=2", "field.length_m=9"});
  Simulation sim(s);
  test::runToEnd(sim);
  const std::vector<TraceRow>& trace = sim.trace();
  ASSERT_GE(trace.size(), 2u);
  EXPECT_EQ(trace[0].t_s, 0.0);
  // The tractor starts run_up_m before the run (its first steps settle it
  // on its tyres by about 2 cm).
  EXPECT_NEAR(trace[0].distance_m, -s.tractor.run_up_m, 0.05);
  EXPECT_NEAR(trace[0].distance_m, trace[1].distance_m, 0.05);
  // 1 mm: far more than a tractor drifts sideways in one trace interval.
  EXPECT_NEAR(trace[0].tractor_y_m, trace[1].tractor_y_m, 1e-3);
  EXPECT_NEAR(trace[0].tractor_nominal_y_m, trace[1].tractor_nominal_y_m, 1e-3);
}

}  // namespace
}  // namespace rowsim::run
