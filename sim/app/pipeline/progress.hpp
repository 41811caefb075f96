#pragma once
// How far a run is, on stderr: a line redrawn in place on a terminal, with
// the time left; where stderr is not a terminal (a log, CI), silent, or for
// long runs (rendered ones) one line at every 10 %.

#include <chrono>
#include <cstddef>
#include <functional>
#include <string>

namespace rowsim::app {

class Progress {
 public:
  enum class Mode {
    kQuiet,     // nothing
    kTerminal,  // the redrawn line, only on a terminal
    kLogged,    // the redrawn line on a terminal, else a line per 10 %
  };
  Progress(std::string label, Mode mode);
  ~Progress();  // clears the line, also when the run ends by an exception
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;
  // fraction 0..1; `note`, if given, says a few words ("frame 120") and is
  // asked only when a line is written. Redraws at most a few times a second.
  void update(double fraction, double sim_time_s,
              const std::function<std::string()>& note = nullptr);
  void finish();

 private:
  std::string label_;
  bool terminal_;                // redraw a line in place
  bool logged_;                  // write a line per 10 % instead
  int logged_tenths_ = 0;        // the last 10 % step written
  std::size_t drawn_width_ = 0;  // characters of the line on the terminal, 0 if none
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_;
};

}  // namespace rowsim::app
