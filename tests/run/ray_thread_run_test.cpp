// A run whose laser rays are cast on a second thread (Simulation's
// `threads` 2) computes exactly what a run on one thread does: every face,
// trace row and station bit for bit, with plant meshes joining the world
// while rays are in flight, and with the scan in progress read between
// steps as a renderer reads it.

#include <gtest/gtest.h>

#include "tests/run/same_run.hpp"
#include "tests/run/short_run.hpp"

namespace rowsim::run {
namespace {

using test::expectSame;
using test::Outputs;
using test::runWith;

TEST(RaysOnASecondThread, AFieldRunIsTheSameBitForBit) {
  // The slide's short stroke lets the fan wander over the neighbouring
  // rows, whose plant meshes join the world during the run; the tiles
  // come and go every metre.
  const scenario::Scenario s = test::shippedScenario(
      "scenarios/field/soybean_1.5.yaml",
      {"tractor.run_length_m=8", "field.length_m=16", "implement.stroke_mm=10",
       "driver.weave_rms_mm=500", "driver.weave_correlation_m=3"});
  const Outputs one = runWith(s, 1, 0);
  EXPECT_GT(one.faces.size(), 100u);
  expectSame(one, runWith(s, 2, 0));
}

TEST(RaysOnASecondThread, FacesWaitingAsLongAsTheValvesDeadTimeChangeNothing) {
  // A face waits for its rays and the controller until its command could
  // reach the spool: with a long dead time, several faces wait at once and
  // many trace rows are brought up to date; with none, no face waits.
  for (const char* dead_time : {"hydraulics.dead_time_s=0.4", "hydraulics.dead_time_s=0"}) {
    const scenario::Scenario s = test::shippedScenario(
        "scenarios/field/soybean_1.0.yaml",
        {"tractor.run_length_m=5", "field.length_m=14", "sim.trace_rate_hz=500", dead_time});
    const Outputs one = runWith(s, 1, 0);
    EXPECT_GT(one.faces.size(), 50u) << dead_time;
    expectSame(one, runWith(s, 2, 0));
  }
}

TEST(RaysOnASecondThread, ReadingTheScanInProgressChangesNothing) {
  // A renderer reads the face being swept between steps: the answers in
  // flight are waited for then, and what they are does not change.
  const scenario::Scenario s = test::shippedScenario(
      "scenarios/field/soybean_0.5.yaml", {"tractor.run_length_m=3", "field.length_m=12"});
  const Outputs read = runWith(s, 2, 7);
  EXPECT_GT(read.scan_in_progress_y_m.size(), 1000u);
  Outputs unread = runWith(s, 2, 0);
  unread.scan_in_progress_y_m = read.scan_in_progress_y_m;
  expectSame(read, unread);
  expectSame(read, runWith(s, 1, 7));
}

TEST(RaysOnASecondThread, ARigRunIsTheSameBitForBit) {
  // The rig's target moves every step: its rays stay on the stepping
  // thread whatever the run may use.
  const scenario::Scenario s = test::shippedScenario("scenarios/indoor/step_100mm.yaml", {});
  const Outputs one = runWith(s, 1, 0);
  EXPECT_GT(one.faces.size(), 50u);
  expectSame(one, runWith(s, 2, 0));
}

}  // namespace
}  // namespace rowsim::run
