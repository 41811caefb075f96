#pragma once
// Paces simulated time to the wall clock, for hardware in the loop: the
// simulation may never run ahead of real time; when it falls behind (a slow
// step, a late reply) it runs on at full speed until it has caught up.

#include <chrono>
#include <optional>

namespace rowsim {

class RealtimePacer {
 public:
  // Returns once the wall clock has reached simulated time `t_s`; the first
  // call sets the origin (wall time of simulated time 0), so the time spent
  // setting up the world does not count. Sleeps interruptibly.
  void waitUntil(double t_s);

 private:
  std::optional<std::chrono::steady_clock::time_point> origin_;
};

}  // namespace rowsim
