#include "render/reports/plot/thesis_figures.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "png_check.hpp"
#include "render/reports/plot/figure_writer.hpp"
#include "test_output.hpp"

namespace rowsim::plot {
namespace {

using test::freshOutputDir;
using test::isPlotPng;
using test::isSvg;

constexpr double kPi = 3.14159265358979323846;
// Metres to millimetres is one multiplication: exact to rounding.
constexpr double kConversionTolerance_mm = 1e-9;

#define REQUIRE_GNUPLOT() \
  if (!gnuplotAvailable()) GTEST_SKIP() << "gnuplot is not installed (gnuplot-nox)"

void expectWritten(const Figure& figure, const std::string& name) {
  const auto stem = freshOutputDir() / name;
  writeFigure(figure, stem);
  EXPECT_TRUE(isPlotPng(stem.string() + ".png"));
  EXPECT_TRUE(isSvg(stem.string() + ".svg"));
}

// A 20 m field run sampled every 0.2 m (6.2.2.2): tractor weaving by up to
// about 80 mm, the implement within 20 mm.
struct FieldRun {
  std::vector<double> distance_m, tractor_y_m, implement_y_m;
  FieldRun() {
    for (int i = 0; i <= 100; ++i) {
      const double s = 0.2 * i;
      distance_m.push_back(s);
      tractor_y_m.push_back(0.05 * std::sin(s / 3.0) + 0.03 * std::sin(1.3 * s));
      implement_y_m.push_back(0.012 * std::sin(s / 1.5 + 1.0));
    }
  }
};

// A 100 mm step at 1.0 s answered by a ramp (figure 6.6's shape).
struct StepRun {
  std::vector<double> t_s, target_y_m, implement_y_m, voltage_v;
  StepRun() {
    for (int i = 0; i <= 400; ++i) {
      const double t = 0.01 * i;
      t_s.push_back(t);
      target_y_m.push_back(t >= 1.0 ? 0.1 : 0.0);
      implement_y_m.push_back(std::clamp(0.1 * (t - 1.29), 0.0, 0.095));
      voltage_v.push_back(t >= 1.22 && t < 2.24 ? 5.0 : 0.0);
    }
  }
};

TEST(FieldRunFigure, PlotsOffsetsInMillimetresAgainstDistance) {
  const FieldRun run;
  const Figure figure =
      fieldRunFigure("Line marker, 1.0 m/s", run.distance_m, run.tractor_y_m, run.implement_y_m);
  ASSERT_EQ(figure.panels.size(), 1u);
  const Panel& panel = figure.panels[0];
  EXPECT_NE(panel.x_label.find("[m]"), std::string::npos);
  EXPECT_NE(panel.y_label.find("[mm]"), std::string::npos);
  ASSERT_EQ(panel.curves.size(), 2u);
  // The implement is drawn thicker than the tractor, as in figures 6.31/6.32.
  EXPECT_GT(panel.curves[1].line_width, panel.curves[0].line_width);
  EXPECT_NEAR(panel.curves[0].y[10], run.tractor_y_m[10] * 1000.0, kConversionTolerance_mm);
  ASSERT_EQ(panel.horizontal_lines.size(), 1u);
  EXPECT_EQ(panel.horizontal_lines[0].y, 0.0);  // the target line
  REQUIRE_GNUPLOT();
  expectWritten(figure, "field_run");
}

TEST(StepResponseFigure, PlotsPositionAndVoltageOnOneTimeAxis) {
  const StepRun run;
  const Figure figure = stepResponseFigure("Step 100 mm, N = 3, D = ±10 mm", run.t_s,
                                           run.target_y_m, run.implement_y_m, run.voltage_v);
  ASSERT_EQ(figure.panels.size(), 2u);
  EXPECT_NE(figure.panels[0].y_label.find("[mm]"), std::string::npos);
  EXPECT_NE(figure.panels[1].y_label.find("[V]"), std::string::npos);
  EXPECT_EQ(figure.panels[0].x_range, figure.panels[1].x_range);
  EXPECT_NEAR(figure.panels[0].curves[0].y.back(), 100.0, kConversionTolerance_mm);
  EXPECT_EQ(figure.panels[1].curves[0].y, run.voltage_v);  // volts stay volts
  REQUIRE_GNUPLOT();
  expectWritten(figure, "step_response");
}

TEST(CrankFigure, PlotsTargetAndImplementAgainstTime) {
  std::vector<double> t, target, implement;
  for (int i = 0; i <= 12000; ++i) {
    t.push_back(0.01 * i);
    target.push_back(0.075 * std::sin(2.0 * kPi * 0.033 * t.back()));
    // A staircase: the held value of a slightly delayed target.
    implement.push_back(0.075 * std::sin(2.0 * kPi * 0.033 * (std::floor(t.back()) - 0.3)));
  }
  const Figure figure = crankFigure("Crank 0.033 Hz, D = ±10 mm", t, target, implement);
  ASSERT_EQ(figure.panels.size(), 1u);
  EXPECT_NE(figure.panels[0].x_label.find("[s]"), std::string::npos);
  EXPECT_NE(figure.panels[0].y_label.find("[mm]"), std::string::npos);
  REQUIRE_GNUPLOT();
  expectWritten(figure, "crank");
}

TEST(BodeFigure, PlotsGainAndPhaseOnALogAxisWithTheMinus3dBLine) {
  BodeSeries rowsim{"rowsim, D = ±10 mm", {}, std::nullopt};
  BodeSeries wide{"rowsim, D = ±20 mm", {}, std::nullopt};
  for (const double f : {0.025, 0.033, 0.04, 0.05, 0.06, 0.08, 0.1, 0.17, 0.2, 0.25, 0.33}) {
    const double w_tau = 2.0 * kPi * f * 0.6;
    rowsim.points.push_back(
        {f, -10.0 * std::log10(1.0 + w_tau * w_tau), std::atan(w_tau) * 180.0 / kPi});
    wide.points.push_back(
        {f, rowsim.points.back().gain_db - 0.8, rowsim.points.back().phase_lag_deg + 8.0});
  }
  rowsim.bandwidth = metrics::bandwidth3dB(rowsim.points);
  BodeSeries thesis{"thesis, D = ±10 mm",
                    {{0.025, 0.0, 5.0}, {0.25, -2.8, 56.0}, {0.33, -4.0, 75.0}},
                    std::nullopt};
  const Figure figure = bodeFigure("Frequency response", {rowsim, wide}, {thesis});
  ASSERT_EQ(figure.panels.size(), 2u);
  EXPECT_TRUE(figure.panels[0].log_x);
  EXPECT_TRUE(figure.panels[1].log_x);
  EXPECT_NE(figure.panels[0].y_label.find("[dB]"), std::string::npos);
  EXPECT_NE(figure.panels[1].y_label.find("[deg]"), std::string::npos);
  ASSERT_EQ(figure.panels[0].horizontal_lines.size(), 1u);
  EXPECT_EQ(figure.panels[0].horizontal_lines[0].y, -3.0);
  // Two rowsim series, one bandwidth marker, one reference: four gain curves.
  EXPECT_EQ(figure.panels[0].curves.size(), 4u);
  EXPECT_EQ(figure.panels[0].curves[3].style, Curve::Style::Points);
  REQUIRE_GNUPLOT();
  expectWritten(figure, "bode");
}

TEST(ThesisFigures, RejectSeriesOfUnequalSize) {
  EXPECT_THROW(fieldRunFigure("x", {0.0, 1.0}, {0.0}, {0.0, 1.0}), std::invalid_argument);
  EXPECT_THROW(stepResponseFigure("x", {0.0}, {0.0}, {0.0}, {}), std::invalid_argument);
  EXPECT_THROW(crankFigure("x", {}, {}, {}), std::invalid_argument);
  EXPECT_THROW(bodeFigure("x", {}), std::invalid_argument);
  EXPECT_THROW(bodeFigure("x", {BodeSeries{"empty", {}, std::nullopt}}), std::invalid_argument);
}

}  // namespace
}  // namespace rowsim::plot
