#include "render/reports/plot/figure_writer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "png_check.hpp"
#include "render/reports/plot/gnuplot_run.hpp"
#include "test_output.hpp"

namespace rowsim::plot {
namespace {

using test::freshOutputDir;
using test::isPlotPng;
using test::isSvg;
using test::readFile;

Figure sineFigure(const std::string& title) {
  Curve curve;
  curve.label = title;
  for (int i = 0; i <= 200; ++i) {
    curve.x.push_back(i * 0.05);
    curve.y.push_back(75.0 * std::sin(i * 0.05));
  }
  Panel panel;
  panel.title = title;
  panel.x_label = "time [s]";
  panel.y_label = "lateral position [mm]";
  panel.curves.push_back(curve);
  Figure figure;
  figure.title = title;
  figure.panels.push_back(panel);
  return figure;
}

#define REQUIRE_GNUPLOT() \
  if (!gnuplotAvailable()) GTEST_SKIP() << "gnuplot is not installed (gnuplot-nox)"

TEST(WriteFigure, WritesAPngAndAnSvg) {
  REQUIRE_GNUPLOT();
  const auto stem = freshOutputDir() / "sine";
  writeFigure(sineFigure("sine"), stem);
  EXPECT_TRUE(isPlotPng(stem.string() + ".png"));
  EXPECT_TRUE(isSvg(stem.string() + ".svg"));
}

TEST(WriteFigure, SurvivesLabelsWithQuotesUnderscoresAndMarkup) {
  REQUIRE_GNUPLOT();
  const std::string tricky = "it's \"N_3\" D^10 {mm} @home & <b> $data \\n";
  const auto stem = freshOutputDir() / "tricky labels_it's";
  writeFigure(sineFigure(tricky), stem);
  EXPECT_TRUE(isPlotPng(stem.string() + ".png"));
  ASSERT_TRUE(isSvg(stem.string() + ".svg"));
  // The SVG holds the text literally (noenhanced: no subscript for _, no
  // superscript for ^), with & and < escaped by gnuplot's svg terminal.
  EXPECT_NE(
      readFile(stem.string() + ".svg").find("it's \"N_3\" D^10 {mm} @home &amp; &lt;b> $data \\n"),
      std::string::npos);
}

TEST(WriteFigure, CreatesTheFolderAndReplacesOldFiles) {
  REQUIRE_GNUPLOT();
  const auto dir = freshOutputDir() / "new" / "folder";
  writeFigure(sineFigure("first"), dir / "figure");
  writeFigure(sineFigure("second"), dir / "figure");
  EXPECT_NE(readFile(dir / "figure.svg").find("second"), std::string::npos);
  EXPECT_EQ(readFile(dir / "figure.svg").find("first"), std::string::npos);
}

TEST(WriteFigure, ReportsAMissingGnuplotNamingTheFile) {
  const auto stem = freshOutputDir() / "no_gnuplot";
  const test::ScopedPath no_programs("/nonexistent-rowsim-path");
  EXPECT_FALSE(gnuplotAvailable());
  try {
    writeFigure(sineFigure("sine"), stem);
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("no_gnuplot.png"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("gnuplot"), std::string::npos);
  }
}

TEST(WriteFigure, ReportsAnUnwritableFolder) {
  REQUIRE_GNUPLOT();
  const auto dir = freshOutputDir();
  std::ofstream(dir / "plain_file") << "not a folder";
  EXPECT_THROW(writeFigure(sineFigure("sine"), dir / "plain_file" / "figure"), std::runtime_error);
}

TEST(WriteFigure, RejectsAMalformedFigureBeforeRunningAnything) {
  Figure figure = sineFigure("sine");
  figure.panels[0].curves[0].y.pop_back();
  EXPECT_THROW(writeFigure(figure, freshOutputDir() / "bad"), std::invalid_argument);
}

TEST(RunGnuplot, ReturnsTheExitStatusAndMessagesOfAFailingScript) {
  REQUIRE_GNUPLOT();
  const GnuplotRun run = runGnuplot("plot no_such_function(x)\n");
  EXPECT_NE(run.exit_status, 0);
  EXPECT_NE(run.output.find("no_such_function"), std::string::npos) << run.output;
}

TEST(RunGnuplot, SurvivesAGnuplotThatStopsReadingEarly) {
  REQUIRE_GNUPLOT();
  // gnuplot exits at the first line; the 8 MB after it would fill the pipe
  // and raise SIGPIPE in a writer that did not guard against it.
  const std::string script = "exit\n" + std::string(8 << 20, '#');
  const GnuplotRun run = runGnuplot(script);
  EXPECT_EQ(run.exit_status, 0);
}

TEST(RunGnuplot, ThrowsWhenGnuplotCannotBeStarted) {
  const test::ScopedPath no_programs("/nonexistent-rowsim-path");
  EXPECT_THROW(runGnuplot("exit\n"), std::runtime_error);
}

}  // namespace
}  // namespace rowsim::plot
