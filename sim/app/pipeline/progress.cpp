#include "sim/app/pipeline/progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace rowsim::app {
namespace {

// "1 min 05 s", "12 s": the time left, from the pace so far.
std::string timeLeftText(double elapsed_s, double fraction) {
  // Below 2 % the pace says little yet.
  if (fraction < 0.02 || fraction >= 1.0) return "";
  const long left_s = static_cast<long>(elapsed_s * (1.0 - fraction) / fraction + 0.5);
  char text[64];
  if (left_s >= 60) {
    std::snprintf(text, sizeof text, "%ld min %02ld s left", left_s / 60, left_s % 60);
  } else {
    std::snprintf(text, sizeof text, "%ld s left", left_s);
  }
  return text;
}

}  // namespace

Progress::Progress(std::string label, Mode mode)
    : label_(std::move(label)),
      terminal_(mode != Mode::kQuiet && ::isatty(STDERR_FILENO) == 1),
      logged_(mode == Mode::kLogged && !terminal_),
      start_(std::chrono::steady_clock::now()),
      last_(start_) {}

Progress::~Progress() { finish(); }

void Progress::update(double fraction, double sim_time_s,
                      const std::function<std::string()>& note) {
  if (!terminal_ && !logged_) return;
  const auto now = std::chrono::steady_clock::now();
  const int tenths = static_cast<int>(fraction * 10);
  if (logged_ ? tenths <= logged_tenths_ : now - last_ < std::chrono::milliseconds(200)) return;
  last_ = now;
  logged_tenths_ = tenths;
  const double elapsed_s = std::chrono::duration<double>(now - start_).count();
  std::string details = note ? note() : std::string();
  const std::string left = timeLeftText(elapsed_s, fraction);
  if (!left.empty()) details += (details.empty() ? "" : ", ") + left;
  if (logged_) {
    std::fprintf(stderr, "%s: %d %%  t = %.1f s%s%s\n", label_.c_str(), tenths * 10, sim_time_s,
                 details.empty() ? "" : "  ", details.c_str());
    return;
  }
  constexpr int kWidth = 30;
  const int filled = static_cast<int>(fraction * kWidth + 0.5);
  const int percent = static_cast<int>(fraction * 100 + 0.5);
  char line[512];
  const int length =
      std::snprintf(line, sizeof line, "%s [%.*s%*s] %3d%%  t = %.1f s%s%s", label_.c_str(), filled,
                    "==============================", kWidth - filled, "", percent, sim_time_s,
                    details.empty() ? "" : "  ", details.c_str());
  // Spaces over what a longer earlier line left.
  const std::size_t width = length > 0 ? static_cast<std::size_t>(length) : 0;
  std::fprintf(stderr, "\r%s%*s", line,
               static_cast<int>(drawn_width_ > width ? drawn_width_ - width : 0), "");
  std::fflush(stderr);
  drawn_width_ = std::max(drawn_width_, width);
}

void Progress::finish() {
  if (drawn_width_ == 0) return;
  std::fprintf(stderr, "\r%*s\r", static_cast<int>(drawn_width_), "");
  std::fflush(stderr);
  drawn_width_ = 0;
}

}  // namespace rowsim::app
