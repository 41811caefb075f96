// A target line surveyed in a real field (field.line_csv): the groove is
// cut along the spline through the surveyed points, and in closed loop the
// implement follows it. tests/data/surveyed_line.csv bends 120 mm either
// way over 16 m, far more than the implement's error, so a run that ignored
// the survey would show it.

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "sim/run/field_scene.hpp"
#include "sim/run/records.hpp"
#include "sim/run/simulation.hpp"
#include "tests/run/short_run.hpp"

namespace rowsim::run {
namespace {

double rms(const std::vector<double>& values) {
  double sum = 0;
  for (const double v : values) sum += v * v;
  return std::sqrt(sum / static_cast<double>(values.size()));
}

TEST(SurveyedLine, TheImplementFollowsTheSurveyedGroove) {
  const std::string csv = std::string(ROWSIM_SOURCE_DIR) + "/tests/data/surveyed_line.csv";
  const scenario::Scenario s = test::shippedScenario(
      "scenarios/field/line_marker_1.0.yaml",
      {"field.line_csv=" + csv, "tractor.run_length_m=12", "field.length_m=22"});
  Simulation sim(s);

  // The line is the natural spline through the points (first and last: 0 m
  // and 32 m), here at a knot and between knots.
  const FieldScene* scene = sim.stage().fieldScene();
  ASSERT_NE(scene, nullptr);
  EXPECT_NEAR(scene->line.y_m(2.0), 0.0875, 1e-12);
  EXPECT_NEAR(scene->line.y_m(4.0), 0.1253, 1e-12);
  EXPECT_GT(scene->line.y_m(3.0), 0.0875);  // between the rising knots

  test::runToEnd(sim);
  std::vector<double> target_swing_m, error_m;
  double mean_target_m = 0;
  for (const TraceRow& row : sim.trace()) mean_target_m += row.target_y_m;
  mean_target_m /= static_cast<double>(sim.trace().size());
  for (const TraceRow& row : sim.trace()) {
    if (row.distance_m < 0.0) continue;  // the run-up
    target_swing_m.push_back(row.target_y_m - mean_target_m);
    error_m.push_back(row.implement_y_m - row.target_y_m);
  }
  ASSERT_FALSE(error_m.empty());
  // The line swings by about 85 mm RMS over the run; the implement stays on
  // it to within the groove runs' usual error (10-20 mm RMS, table 6.3).
  EXPECT_GT(rms(target_swing_m), 0.05);
  EXPECT_LT(rms(error_m), 0.025);
  RecordProperty("target_swing_rms_mm", std::to_string(1e3 * rms(target_swing_m)));
  RecordProperty("implement_error_rms_mm", std::to_string(1e3 * rms(error_m)));
}

}  // namespace
}  // namespace rowsim::run
