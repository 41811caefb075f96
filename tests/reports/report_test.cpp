#include "render/reports/html/report.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <stdexcept>
#include <string>

#include "render/reports/html/base64.hpp"
#include "render/reports/html/html_escape.hpp"
#include "test_output.hpp"

namespace rowsim::report {
namespace {

using plot::test::freshOutputDir;
using plot::test::readFile;

TEST(Base64Encode, MatchesTheRfc4648TestVectors) {
  EXPECT_EQ(base64Encode(""), "");
  EXPECT_EQ(base64Encode("f"), "Zg==");
  EXPECT_EQ(base64Encode("fo"), "Zm8=");
  EXPECT_EQ(base64Encode("foo"), "Zm9v");
  EXPECT_EQ(base64Encode("foob"), "Zm9vYg==");
  EXPECT_EQ(base64Encode("fooba"), "Zm9vYmE=");
  EXPECT_EQ(base64Encode("foobar"), "Zm9vYmFy");
  EXPECT_EQ(base64Encode(std::string("\xff\x00\x80", 3)), "/wCA");
}

TEST(HtmlEscape, EscapesMarkupAndQuotesButNotUtf8) {
  EXPECT_EQ(htmlEscape("<b>\"a\" & 'b'</b> ±10 mm"),
            "&lt;b&gt;&quot;a&quot; &amp; &#39;b&#39;&lt;/b&gt; ±10 mm");
}

// The first 8 bytes of every PNG and a few more: enough to check the
// embedding without drawing anything.
std::filesystem::path fakePng(const std::filesystem::path& dir) {
  const auto path = dir / "figure_6_6.png";
  std::ofstream(path, std::ios::binary) << std::string("\x89PNG\r\n\x1a\nrowsim", 14);
  return path;
}

ReportPage samplePage(const std::filesystem::path& image) {
  ReportSection section;
  section.heading = "Step response <N = 3, D = 10 mm>";
  section.facts = {{"step distance", "100 mm"}, {"seed", "7 & 8"}};
  section.metrics = {{"settling time", "1.38", "s", "1.4 ± 0.2 (table 6.2)", "pass"},
                     {"dead time", "0.15", "s", "0.07 ± 0.03", "fail"},
                     {"residual error", "4.1", "mm", "", ""}};
  section.images = {image};
  section.preformatted = "if (a < b) return \"x\";";
  ReportPage page;
  page.title = "rowsim report: \"indoor\" trials";
  page.subtitle = "N_3 & D_10";
  page.sections = {section};
  return page;
}

TEST(WriteReport, WritesOneSelfContainedPage) {
  const auto dir = freshOutputDir();
  const auto html_path = dir / "out" / "report.html";
  writeReport(samplePage(fakePng(dir)), html_path);
  const std::string html = readFile(html_path);
  // The image travels inside the page: the PNG signature in base64.
  EXPECT_NE(html.find("src=\"data:image/png;base64,iVBORw0KGgpyb3dzaW0=\""), std::string::npos);
  EXPECT_NE(html.find("<style>"), std::string::npos);
  EXPECT_EQ(html.find("<link"), std::string::npos);  // no external style sheet
  EXPECT_EQ(html.find("<script"), std::string::npos);
  // Every text is escaped.
  EXPECT_NE(html.find("<title>rowsim report: &quot;indoor&quot; trials</title>"),
            std::string::npos);
  EXPECT_NE(html.find("Step response &lt;N = 3, D = 10 mm&gt;"), std::string::npos);
  EXPECT_NE(html.find("7 &amp; 8"), std::string::npos);
  EXPECT_NE(html.find("if (a &lt; b) return &quot;x&quot;;"), std::string::npos);
  // Verdicts are coloured by class and counted.
  EXPECT_NE(html.find("<td class=\"pass\">pass</td>"), std::string::npos);
  EXPECT_NE(html.find("<td class=\"fail\">fail</td>"), std::string::npos);
  EXPECT_NE(html.find("1 pass, 1 fail"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(html_path.string() + ".partial"));
}

TEST(WriteReport, EmbedsSvgAsSvg) {
  const auto dir = freshOutputDir();
  const auto svg = dir / "plot.svg";
  std::ofstream(svg) << "<svg xmlns=\"http://www.w3.org/2000/svg\"/>";
  writeReport(samplePage(svg), dir / "report.html");
  EXPECT_NE(readFile(dir / "report.html").find("data:image/svg+xml;base64,"), std::string::npos);
}

TEST(WriteReport, PlaysAVideoBesideThePageWithAnEmbeddedPoster) {
  const auto dir = freshOutputDir();
  ReportPage page = samplePage(fakePng(dir));
  page.sections[0].video = "video.mp4";
  page.sections[0].video_poster = fakePng(dir);
  writeReport(page, dir / "report.html");
  const std::string html = readFile(dir / "report.html");
  // the video by its name beside the page (not embedded), the poster as a data: URI
  EXPECT_NE(html.find("<video controls preload=\"metadata\" src=\"video.mp4\" "
                      "poster=\"data:image/png;base64,"),
            std::string::npos);
  EXPECT_EQ(html.find("data:video"), std::string::npos);
  // no video: no element
  writeReport(samplePage(fakePng(dir)), dir / "plain.html");
  EXPECT_EQ(readFile(dir / "plain.html").find("<video"), std::string::npos);
}

TEST(WriteReport, NamesAMissingImage) {
  const auto dir = freshOutputDir();
  try {
    writeReport(samplePage(dir / "no_such_figure.png"), dir / "report.html");
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("no_such_figure.png"), std::string::npos);
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "report.html"));
}

TEST(WriteReport, RejectsAnImageOfUnknownTypeAndAnUnknownVerdict) {
  const auto dir = freshOutputDir();
  const auto text = dir / "notes.txt";
  std::ofstream(text) << "not an image";
  EXPECT_THROW(writeReport(samplePage(text), dir / "report.html"), std::invalid_argument);
  ReportPage page = samplePage(fakePng(dir));
  page.sections[0].metrics[0].verdict = "PASS";
  EXPECT_THROW(writeReport(page, dir / "report.html"), std::invalid_argument);
}

TEST(WriteReport, NamesAnUnwritablePath) {
  const auto dir = freshOutputDir();
  std::ofstream(dir / "plain_file") << "not a folder";
  const auto html_path = dir / "plain_file" / "report.html";
  try {
    writeReport(samplePage(fakePng(dir)), html_path);
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find(html_path.string()), std::string::npos);
  }
}

}  // namespace
}  // namespace rowsim::report
