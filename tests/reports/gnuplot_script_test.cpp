#include "render/reports/plot/gnuplot_script.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace rowsim::plot {
namespace {

Figure oneCurve() {
  Figure figure;
  Panel panel;
  Curve curve;
  curve.label = "implement";
  curve.x = {0.0, 1.0, 2.0};
  curve.y = {0.5, std::nan(""), 1.5};
  panel.curves.push_back(curve);
  figure.panels.push_back(panel);
  return figure;
}

TEST(GnuplotQuoted, DoublesSingleQuotesAndLeavesEverythingElseLiteral) {
  EXPECT_EQ(gnuplotQuoted("it's"), "'it''s'");
  EXPECT_EQ(gnuplotQuoted("a_b^c {d} @e \\n \"f\" $g"), "'a_b^c {d} @e \\n \"f\" $g'");
  EXPECT_EQ(gnuplotQuoted("two\nlines"), "'two lines'");
  EXPECT_EQ(gnuplotQuoted(""), "''");
}

TEST(GnuplotScript, CarriesTheDataInlineAndDrawsBothFiles) {
  const std::string script = gnuplotScript(oneCurve(), "/tmp/a'b.png", "/tmp/a'b.svg");
  EXPECT_NE(script.find("$p0c0 << EOD\n0 0.5\n1 NaN\n2 1.5\nEOD\n"), std::string::npos) << script;
  EXPECT_NE(script.find("set output '/tmp/a''b.png'"), std::string::npos);
  EXPECT_NE(script.find("set output '/tmp/a''b.svg'"), std::string::npos);
  EXPECT_NE(script.find("pngcairo size 1200,700 noenhanced"), std::string::npos);
  EXPECT_NE(script.find("svg size 1200,700 dynamic noenhanced"), std::string::npos);
}

TEST(GnuplotScript, GivesEachPanelAutomaticHeight) {
  Figure figure = oneCurve();
  EXPECT_EQ(figureHeightPx(figure), 700);
  figure.panels.push_back(figure.panels.front());
  EXPECT_EQ(figureHeightPx(figure), 1100);
  figure.height_px = 500;
  EXPECT_EQ(figureHeightPx(figure), 500);
}

TEST(ValidateFigure, RejectsWhatGnuplotWouldChokeOn) {
  Figure no_panels;
  EXPECT_THROW(validateFigure(no_panels), std::invalid_argument);

  Figure no_curves = oneCurve();
  no_curves.panels[0].curves.clear();
  EXPECT_THROW(validateFigure(no_curves), std::invalid_argument);

  Figure unequal = oneCurve();
  unequal.panels[0].curves[0].y.pop_back();
  EXPECT_THROW(validateFigure(unequal), std::invalid_argument);

  Figure bad_colour = oneCurve();
  bad_colour.panels[0].curves[0].colour = "red' lw 99";
  EXPECT_THROW(validateFigure(bad_colour), std::invalid_argument);

  Figure zero_on_log_axis = oneCurve();
  zero_on_log_axis.panels[0].log_x = true;
  EXPECT_THROW(validateFigure(zero_on_log_axis), std::invalid_argument);

  Figure infinite_x = oneCurve();
  infinite_x.panels[0].curves[0].x[1] = std::numeric_limits<double>::infinity();
  EXPECT_THROW(validateFigure(infinite_x), std::invalid_argument);

  Figure nothing_to_draw = oneCurve();
  nothing_to_draw.panels[0].curves[0].y = {std::nan(""), std::nan(""), std::nan("")};
  EXPECT_THROW(validateFigure(nothing_to_draw), std::invalid_argument);

  Figure empty_range = oneCurve();
  empty_range.panels[0].x_range = std::make_pair(1.0, 1.0);
  EXPECT_THROW(validateFigure(empty_range), std::invalid_argument);

  EXPECT_NO_THROW(validateFigure(oneCurve()));
}

}  // namespace
}  // namespace rowsim::plot
