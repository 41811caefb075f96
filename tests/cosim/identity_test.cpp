// isolate: gives the same bytes as in-process: trace.csv, stations.csv,
// faces.csv and every metric but those timing the computer, for all six
// field scenarios and the three step scenarios, each at full length.

#include <gtest/gtest.h>

#include <string>

#include "run_comparison.hpp"

namespace rowsim::test {
namespace {

class IsolateIdentity : public ::testing::TestWithParam<const char*> {};

TEST_P(IsolateIdentity, GivesTheSameBytesAsInProcess) {
  const std::string name = GetParam();
  const std::string scenario = std::string(ROWSIM_SOURCE_DIR) + "/scenarios/" + name + ".yaml";
  const std::string tag = name.substr(name.find('/') + 1);
  const auto in_process = freshDir("identity_in_process_" + tag);
  const auto isolated = freshDir("identity_isolate_" + tag);
  // The exit status includes the scenario's expectations: both must agree on it.
  const CommandResult a =
      runRowsim("run " + scenario + " --quiet --no-report --out " + in_process.string());
  const CommandResult b = runRowsim(
      "run " + scenario + " --quiet --no-report --controller isolate: --out " + isolated.string());
  ASSERT_NE(a.exit_code, 2) << a.output;
  ASSERT_EQ(a.exit_code, b.exit_code) << b.output;
  expectSameRun(in_process, isolated, name.rfind("field/", 0) == 0);
  EXPECT_EQ(readJson(isolated / "summary.json")["controller"]["transport"], "isolate");
}

INSTANTIATE_TEST_SUITE_P(Cosim, IsolateIdentity,
                         ::testing::Values("field/line_marker_0.5", "field/line_marker_1.0",
                                           "field/line_marker_1.5", "field/soybean_0.5",
                                           "field/soybean_1.0", "field/soybean_1.5",
                                           "indoor/step_60mm", "indoor/step_100mm",
                                           "indoor/step_140mm"),
                         [](const auto& info) {
                           std::string name = info.param;
                           for (char& c : name) c = (c == '/' || c == '.') ? '_' : c;
                           return name;
                         });

}  // namespace
}  // namespace rowsim::test
