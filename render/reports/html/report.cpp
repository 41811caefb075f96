#include "render/reports/html/report.hpp"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include "render/reports/html/base64.hpp"
#include "render/reports/html/html_escape.hpp"

namespace rowsim::report {
namespace {

constexpr const char* kStyle = R"(
body { font-family: "DejaVu Sans", system-ui, sans-serif; color: #222; line-height: 1.45;
       max-width: 1250px; margin: 2em auto; padding: 0 1em; }
h1 { margin-bottom: 0.2em; }
.subtitle { color: #555; margin-top: 0; }
.summary { font-weight: bold; }
nav ol { columns: 2; }
section { border-top: 1px solid #ccc; margin-top: 2em; }
video { max-width: 100%; }
table { border-collapse: collapse; margin: 1em 0; }
th, td { border: 1px solid #ccc; padding: 0.3em 0.7em; text-align: left; vertical-align: top; }
th { background: #f2f2f2; }
table.facts th { font-weight: normal; color: #444; }
td.value { text-align: right; font-variant-numeric: tabular-nums; }
td.pass { background: #e2f3e2; color: #145214; font-weight: bold; }
td.fail { background: #f9dede; color: #8a1414; font-weight: bold; }
figure { margin: 1.5em 0; }
img { max-width: 100%; height: auto; border: 1px solid #e4e4e4; }
figcaption { color: #555; font-size: 0.9em; }
pre { background: #f6f6f6; padding: 1em; overflow-x: auto; }
)";

std::string lowercaseExtension(const std::filesystem::path& path) {
  std::string extension = path.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension;
}

std::string mimeType(const std::filesystem::path& image) {
  const std::string extension = lowercaseExtension(image);
  if (extension == ".png") return "image/png";
  if (extension == ".svg") return "image/svg+xml";
  if (extension == ".jpg" || extension == ".jpeg") return "image/jpeg";
  if (extension == ".gif") return "image/gif";
  throw std::invalid_argument("rowsim::report::writeReport: image " + image.string() +
                              " is not .png, .svg, .jpg or .gif");
}

std::string dataUri(const std::filesystem::path& image) {
  const std::string mime = mimeType(image);
  std::error_code error;
  if (!std::filesystem::is_regular_file(image, error)) {
    throw std::invalid_argument("rowsim::report::writeReport: image " + image.string() +
                                " does not exist");
  }
  std::ifstream in(image, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (!in.good() && !in.eof()) {
    throw std::runtime_error("rowsim::report::writeReport: cannot read image " + image.string());
  }
  return "data:" + mime + ";base64," + base64Encode(bytes);
}

void checkVerdict(const MetricRow& row, const std::string& heading) {
  if (row.verdict != "pass" && row.verdict != "fail" && !row.verdict.empty()) {
    throw std::invalid_argument("rowsim::report::writeReport: metric '" + row.name +
                                "' in section '" + heading + "' has verdict '" + row.verdict +
                                "'; it must be \"pass\", \"fail\" or empty");
  }
}

void writeFacts(const ReportSection& section, std::ostringstream& html) {
  if (section.facts.empty()) return;
  html << "<table class=\"facts\">\n";
  for (const auto& [name, value] : section.facts) {
    html << "<tr><th scope=\"row\">" << htmlEscape(name) << "</th><td>" << htmlEscape(value)
         << "</td></tr>\n";
  }
  html << "</table>\n";
}

void writeMetrics(const ReportSection& section, std::ostringstream& html) {
  if (section.metrics.empty()) return;
  html << "<table class=\"metrics\">\n<thead><tr><th>metric</th><th>value</th><th>unit</th>"
          "<th>expectation</th><th>verdict</th></tr></thead>\n<tbody>\n";
  for (const MetricRow& row : section.metrics) {
    html << "<tr><td>" << htmlEscape(row.name) << "</td><td class=\"value\">"
         << htmlEscape(row.value) << "</td><td>" << htmlEscape(row.unit) << "</td><td>"
         << htmlEscape(row.expectation) << "</td><td"
         << (row.verdict.empty() ? "" : " class=\"" + row.verdict + "\"") << ">"
         << htmlEscape(row.verdict) << "</td></tr>\n";
  }
  html << "</tbody>\n</table>\n";
}

void writeVideo(const ReportSection& section, std::ostringstream& html) {
  if (section.video.empty()) return;
  const std::string name = htmlEscape(section.video);
  html << "<figure><video controls preload=\"metadata\" src=\"" << name << "\"";
  if (!section.video_poster.empty()) html << " poster=\"" << dataUri(section.video_poster) << "\"";
  html << ">" << name << "</video><figcaption>" << name << "</figcaption></figure>\n";
}

void writeImages(const ReportSection& section, std::ostringstream& html) {
  for (const std::filesystem::path& image : section.images) {
    const std::string name = htmlEscape(image.filename().string());
    html << "<figure><img src=\"" << dataUri(image) << "\" alt=\"" << name << "\"><figcaption>"
         << name << "</figcaption></figure>\n";
  }
}

std::string pageHtml(const ReportPage& page) {
  int passed = 0;
  int failed = 0;
  for (const ReportSection& section : page.sections) {
    for (const MetricRow& row : section.metrics) {
      checkVerdict(row, section.heading);
      passed += row.verdict == "pass";
      failed += row.verdict == "fail";
    }
  }

  std::ostringstream html;
  html << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
       << "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
       << "<title>" << htmlEscape(page.title) << "</title>\n<style>" << kStyle
       << "</style>\n</head>\n<body>\n<h1>" << htmlEscape(page.title) << "</h1>\n";
  if (!page.subtitle.empty())
    html << "<p class=\"subtitle\">" << htmlEscape(page.subtitle) << "</p>\n";
  if (passed + failed > 0) {
    html << "<p class=\"summary\">" << passed << " pass, " << failed << " fail</p>\n";
  }
  if (page.sections.size() > 1) {
    html << "<nav><ol>\n";
    for (std::size_t i = 0; i < page.sections.size(); ++i) {
      html << "<li><a href=\"#section-" << i + 1 << "\">" << htmlEscape(page.sections[i].heading)
           << "</a></li>\n";
    }
    html << "</ol></nav>\n";
  }
  for (std::size_t i = 0; i < page.sections.size(); ++i) {
    const ReportSection& section = page.sections[i];
    html << "<section id=\"section-" << i + 1 << "\">\n<h2>" << htmlEscape(section.heading)
         << "</h2>\n";
    writeFacts(section, html);
    writeMetrics(section, html);
    writeVideo(section, html);
    writeImages(section, html);
    if (!section.preformatted.empty()) {
      html << "<pre>" << htmlEscape(section.preformatted) << "</pre>\n";
    }
    html << "</section>\n";
  }
  html << "</body>\n</html>\n";
  return html.str();
}

}  // namespace

void writeReport(const ReportPage& page, const std::filesystem::path& html_path) {
  const std::string html = pageHtml(page);
  const std::string cannot_write =
      "rowsim::report::writeReport: cannot write " + html_path.string();
  std::error_code error;
  if (html_path.has_parent_path()) {
    std::filesystem::create_directories(html_path.parent_path(), error);
    if (error) throw std::runtime_error(cannot_write + ": " + error.message());
  }
  const std::filesystem::path partial(html_path.string() + ".partial");
  {
    std::ofstream out(partial, std::ios::binary | std::ios::trunc);
    out << html;
    out.close();
    if (!out) {
      std::filesystem::remove(partial, error);
      throw std::runtime_error(cannot_write);
    }
  }
  std::filesystem::rename(partial, html_path, error);
  if (error) {
    const std::string reason = error.message();
    std::filesystem::remove(partial, error);
    throw std::runtime_error(cannot_write + ": " + reason);
  }
}

}  // namespace rowsim::report
