#pragma once
// Runs a function in a forked copy of this process and hands back the bytes
// it returns. A library that crashes or never returns on some input (assimp
// 5.2.5 does both on malformed Collada and PLY files) then costs a child
// process, not rowsim, and "never a crash, never a hang" holds for every
// file a user hands it.

#include <chrono>
#include <functional>
#include <string>

#include "sim/os/exit_status.hpp"

namespace rowsim {

struct ForkedCallResult {
  enum class Outcome {
    kReturned,  // `bytes` is what the function returned
    kThrew,     // `bytes` is the what() of the std::exception it threw
    kDied,      // the child ended without an answer; `status` says how
    kTimedOut,  // it ran past the time limit and was killed
  };
  Outcome outcome = Outcome::kDied;
  std::string bytes;
  ExitStatus status;  // how the child ended (kDied)
};

// Forks, runs `work` in the child with the default action for the crash
// signals (SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT: no crash report of
// rowsim's or a sanitizer's, the child just dies), and reads its answer
// through a pipe while waiting at most `time_limit`. The child ends with
// _exit: no atexit handler of rowsim's runs in it. Throws Interrupted on
// SIGINT/SIGTERM (the child is killed first), std::runtime_error if fork
// or pipe fails.
ForkedCallResult callForked(const std::function<std::string()>& work,
                            std::chrono::milliseconds time_limit);

}  // namespace rowsim
