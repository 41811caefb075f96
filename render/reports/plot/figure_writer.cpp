#include "render/reports/plot/figure_writer.hpp"

#include <stdexcept>
#include <string>
#include <system_error>

#include "render/reports/plot/gnuplot_script.hpp"

namespace rowsim::plot {
namespace {

// gnuplot can be chatty; the end of its output holds the error.
constexpr std::size_t kMessageTailChars = 2000;

std::filesystem::path withSuffix(const std::filesystem::path& stem, const char* suffix) {
  return std::filesystem::path(stem.string() + suffix);
}

std::string tail(const std::string& text) {
  return text.size() <= kMessageTailChars ? text
                                          : "..." + text.substr(text.size() - kMessageTailChars);
}

}  // namespace

void writeFigure(const Figure& figure, const std::filesystem::path& stem) {
  const std::filesystem::path png = withSuffix(stem, ".png");
  const std::filesystem::path svg = withSuffix(stem, ".svg");
  if (stem.empty() || stem.string().find_first_of("\n\r") != std::string::npos) {
    throw std::invalid_argument("rowsim::plot::writeFigure: unusable file stem '" + stem.string() +
                                "'");
  }
  const std::string script = gnuplotScript(figure, png, svg);
  if (!gnuplotAvailable()) {
    throw std::runtime_error("rowsim::plot::writeFigure: cannot write " + png.string() +
                             ": gnuplot is not on PATH (install gnuplot-nox)");
  }

  std::error_code error;
  if (stem.has_parent_path()) {
    std::filesystem::create_directories(stem.parent_path(), error);
    if (error) {
      throw std::runtime_error("rowsim::plot::writeFigure: cannot create folder " +
                               stem.parent_path().string() + ": " + error.message());
    }
  }
  // A stale file from an earlier run must not pass for this one's output.
  for (const auto& path : {png, svg}) {
    std::filesystem::remove(path, error);
    if (error) {
      throw std::runtime_error("rowsim::plot::writeFigure: cannot replace " + path.string() + ": " +
                               error.message());
    }
  }

  const GnuplotRun run = runGnuplot(script);
  if (run.exit_status != 0) {
    throw std::runtime_error("rowsim::plot::writeFigure: gnuplot failed (exit status " +
                             std::to_string(run.exit_status) + ") writing " + png.string() +
                             " and " + svg.string() + ":\n" + tail(run.output));
  }
  for (const auto& path : {png, svg}) {
    if (!std::filesystem::exists(path) || std::filesystem::file_size(path, error) == 0) {
      throw std::runtime_error("rowsim::plot::writeFigure: gnuplot left " + path.string() +
                               " missing or empty:\n" + tail(run.output));
    }
  }
}

}  // namespace rowsim::plot
