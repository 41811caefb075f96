// One self-contained HTML report page: it opens from disk with no server
// and no other file, because its images are embedded as data: URIs and its
// style sheet is inline.
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace rowsim::report {

// One row of a metrics table; all fields are display text.
struct MetricRow {
  std::string name;         // e.g. "implement centre RMS"
  std::string value;        // formatted by the caller, e.g. "14.2"
  std::string unit;         // e.g. "mm"
  std::string expectation;  // e.g. "14.5 (table 6.3) ± 3"; empty: none
  std::string verdict;      // "pass", "fail" or "" (no expectation); shown in colour
};

struct ReportSection {
  std::string heading;
  std::vector<std::pair<std::string, std::string>> facts;  // name, value: the run's settings
  std::vector<MetricRow> metrics;
  std::vector<std::filesystem::path> images;  // .png, .svg, .jpg/.jpeg or .gif files, embedded
  // A video the page plays, by its name beside the page (a video is too
  // large to embed): e.g. "video.mp4"; empty: none. Its poster (an image
  // as above, embedded) shows before it plays; empty: none.
  std::string video;
  std::filesystem::path video_poster;
  std::string preformatted;  // shown as is, in a monospace block; empty: none
};

struct ReportPage {
  std::string title;
  std::string subtitle;
  std::vector<ReportSection> sections;
};

// Writes the page to html_path (creating its folder if needed), all text
// HTML-escaped. The file is written beside its final name and renamed into
// place, so a failure never leaves half a report. Throws
// std::invalid_argument naming the image that is missing or of an unknown
// type, or the row whose verdict is not "pass", "fail" or ""; throws
// std::runtime_error naming html_path when it cannot be written.
void writeReport(const ReportPage& page, const std::filesystem::path& html_path);

}  // namespace rowsim::report
