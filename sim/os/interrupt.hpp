#pragma once
// SIGINT, SIGTERM and SIGHUP (unless ignored, as under nohup) end a run
// cleanly: the handler only records the signal
// (async-signal-safe); the step loop and every blocking wait poll it and
// throw Interrupted, so destructors remove partial output folders and stop
// child processes before rowsim exits with 128 + the signal's number.

#include <stdexcept>
#include <string>

namespace rowsim {

class Interrupted : public std::runtime_error {
 public:
  explicit Interrupted(int signal_number);
  int signalNumber() const { return signal_; }
  int exitCode() const { return 128 + signal_; }  // 130 SIGINT, 143 SIGTERM, 129 SIGHUP

 private:
  int signal_;
};

// Installs the SIGINT/SIGTERM handlers (once; later calls do nothing).
void installInterruptHandlers();

// The first SIGINT or SIGTERM received since the handlers were installed, or 0.
int interruptSignal();

// Throws Interrupted when a signal has arrived. Cheap: one atomic load.
void throwIfInterrupted();

}  // namespace rowsim
