// Runs the gnuplot program: a script goes in on its standard input; its
// messages and its exit status come back.
#pragma once

#include <string>

namespace rowsim::plot {

struct GnuplotRun {
  int exit_status;     // the program's exit code; 128 + signal number if a signal ended it
  std::string output;  // the end of what it wrote to standard error (messages, errors, `print`)
};

// True if an executable `gnuplot` is on PATH (sim/core's findExecutable).
bool gnuplotAvailable();

// Feeds `script` to `gnuplot` (a rowsim::ChildProcess, stdout discarded)
// and waits for it to exit. Throws std::runtime_error if gnuplot cannot be
// started (e.g. not on PATH), Interrupted on SIGINT/SIGTERM. A gnuplot that
// exits before reading the whole script is reported through its exit
// status, never by a SIGPIPE that would kill the caller.
GnuplotRun runGnuplot(const std::string& script);

}  // namespace rowsim::plot
