#pragma once
// Deadlines for the tests of bounded waits (child processes, TCP).

#include <chrono>

#include "sim/os/interruptible_wait.hpp"

namespace rowsim::test {

// The steady clock's now plus `seconds` [s].
inline Deadline in(double seconds) {
  using Clock = std::chrono::steady_clock;
  return Clock::now() +
         std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
}

}  // namespace rowsim::test
