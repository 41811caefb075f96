#pragma once
// A progress line on a terminal (stderr); silent when stderr is not one.

#include <chrono>
#include <string>

namespace rowsim::app {

class Progress {
 public:
  Progress(std::string label, bool enabled);
  ~Progress();  // clears the line, also when the run ends by an exception
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;
  // fraction 0..1; redraws at most a few times a second.
  void update(double fraction, double sim_time_s);
  void finish();

 private:
  std::string label_;
  bool enabled_;
  bool drawn_ = false;  // a line is on the terminal
  std::chrono::steady_clock::time_point last_;
};

}  // namespace rowsim::app
