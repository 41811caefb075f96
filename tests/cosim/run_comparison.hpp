#pragma once
// Comparing whole rowsim runs: their output files byte for byte, their
// metrics without those that time the computer rather than the simulation.

#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "../scenario/run_helpers.hpp"

namespace rowsim::test {

// Metrics that measure the computer running the simulation, not the
// simulation: excluded from comparisons.
inline nlohmann::json simulationMetrics(nlohmann::json metrics) {
  metrics.erase("wall_time_s");
  metrics.erase("real_time_factor");
  return metrics;
}

inline void expectSameRun(const std::filesystem::path& a, const std::filesystem::path& b,
                          bool field = true) {
  for (const char* file : {"trace.csv", "faces.csv", "stations.csv"}) {
    if (!field && std::string(file) == "stations.csv") continue;
    const std::string left = readFile(a / file);
    EXPECT_FALSE(left.empty()) << a / file;
    EXPECT_TRUE(left == readFile(b / file)) << file << " differs between " << a << " and " << b;
  }
  EXPECT_EQ(simulationMetrics(readJson(a / "summary.json")["metrics"]),
            simulationMetrics(readJson(b / "summary.json")["metrics"]));
}

// `text` as one word of runRowsim's shell command line.
inline std::string quoted(const std::string& text) {
  std::string word = "'";
  for (char c : text) word += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return word + "'";
}

}  // namespace rowsim::test
