#pragma once
// Two runs computing the same thing, bit for bit: their faces, trace rows
// and stations, and the scan in progress read between steps.

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <vector>

#include "sim/run/simulation.hpp"

namespace rowsim::test {

// Bitwise, so that NaN equals NaN and -0 differs from +0.
inline bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

struct Outputs {
  std::vector<run::FaceRow> faces;
  std::vector<run::TraceRow> trace;
  std::vector<run::StationRow> stations;
  std::vector<double> scan_in_progress_y_m;  // hit_W.y of the samples read between steps
};

// every_steps > 0: reads the scan in progress every that many steps.
inline Outputs runWith(const scenario::Scenario& s, int threads, int every_steps,
                       run::SceneryViewer viewer = run::SceneryViewer::kPhysics) {
  run::Simulation sim(s, threads, {}, viewer);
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

inline void expectSame(const Outputs& one, const Outputs& two) {
  ASSERT_EQ(one.faces.size(), two.faces.size());
  for (std::size_t i = 0; i < one.faces.size(); ++i) {
    const run::FaceRow& a = one.faces[i];
    const run::FaceRow& b = two.faces[i];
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
    const run::TraceRow& a = one.trace[i];
    const run::TraceRow& b = two.trace[i];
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

}  // namespace rowsim::test
