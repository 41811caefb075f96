// A run whose laser rays are cast on a second thread (Simulation's
// `threads` 2) computes exactly what a run on one thread does: every face,
// trace row and station bit for bit, with plant meshes joining the world
// while rays are in flight, and with the scan in progress read between
// steps as a renderer reads it.

#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "sim/run/simulation.hpp"
#include "tests/run/short_run.hpp"

namespace rowsim::run {
namespace {

// Bitwise, so that NaN equals NaN and -0 differs from +0.
bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

struct Outputs {
  std::vector<FaceRow> faces;
  std::vector<TraceRow> trace;
  std::vector<StationRow> stations;
  std::vector<double> scan_in_progress_y_m;  // hit_W.y of the samples read between steps
};

// every_steps > 0: reads the scan in progress every that many steps.
Outputs runWith(const scenario::Scenario& s, int threads, int every_steps) {
  Simulation sim(s, threads);
  Outputs out;
  for (std::int64_t k = 0; !sim.finished(); ++k) {
    sim.step();
    if (every_steps > 0 && k % every_steps == 0) {
      for (const sensor::ScanSample& sample : sim.scanner().current().samples) {
        out.scan_in_progress_y_m.push_back(sample.hit_W.y());
      }
    }
  }
  out.faces = sim.faces();
  out.trace = sim.trace();
  if (const auto* stations = sim.stage().stations()) out.stations = *stations;
  return out;
}

void expectSame(const Outputs& one, const Outputs& two) {
  ASSERT_EQ(one.faces.size(), two.faces.size());
  for (std::size_t i = 0; i < one.faces.size(); ++i) {
    const FaceRow& a = one.faces[i];
    const FaceRow& b = two.faces[i];
    EXPECT_EQ(a.face, b.face);
    EXPECT_TRUE(sameBits(a.t_s, b.t_s));
    EXPECT_EQ(a.samples, b.samples);
    EXPECT_EQ(a.valid, b.valid);
    EXPECT_EQ(a.found, b.found);
    EXPECT_TRUE(sameBits(a.detected_y_m, b.detected_y_m)) << "face " << i;
    EXPECT_TRUE(sameBits(a.truth_y_m, b.truth_y_m)) << "face " << i;
    EXPECT_TRUE(sameBits(a.voltage_v, b.voltage_v)) << "face " << i;
  }
  ASSERT_EQ(one.trace.size(), two.trace.size());
  for (std::size_t i = 0; i < one.trace.size(); ++i) {
    const TraceRow& a = one.trace[i];
    const TraceRow& b = two.trace[i];
    ASSERT_TRUE(sameBits(a.implement_y_m, b.implement_y_m) && sameBits(a.slide_m, b.slide_m) &&
                sameBits(a.tractor_y_m, b.tractor_y_m) && sameBits(a.voltage_v, b.voltage_v) &&
                sameBits(a.detected_y_m, b.detected_y_m) &&
                sameBits(a.cylinder_speed_m_s, b.cylinder_speed_m_s))
        << "trace row " << i << ", t = " << a.t_s << " s";
  }
  ASSERT_EQ(one.stations.size(), two.stations.size());
  for (std::size_t i = 0; i < one.stations.size(); ++i) {
    EXPECT_TRUE(sameBits(one.stations[i].implement_offset_m, two.stations[i].implement_offset_m));
  }
  ASSERT_EQ(one.scan_in_progress_y_m.size(), two.scan_in_progress_y_m.size());
  for (std::size_t i = 0; i < one.scan_in_progress_y_m.size(); ++i) {
    ASSERT_TRUE(sameBits(one.scan_in_progress_y_m[i], two.scan_in_progress_y_m[i])) << i;
  }
}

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
