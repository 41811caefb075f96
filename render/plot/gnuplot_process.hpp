// Runs the gnuplot program: a script goes in on its standard input, its
// messages (standard output and error together) and its exit status come
// back. POSIX only (posix_spawnp, poll).
#pragma once

#include <string>

namespace rowsim::plot {

struct GnuplotRun {
  int exit_status;     // the program's exit code; 128 + signal number if a signal ended it
  std::string output;  // everything it wrote to standard output and error
};

// True if an executable `gnuplot` is on PATH (searched the way
// posix_spawnp searches it: an unset PATH means /bin:/usr/bin, an empty
// entry the current directory).
bool gnuplotAvailable();

// Feeds `script` to `gnuplot` and waits for it to exit. Throws
// std::runtime_error if gnuplot cannot be started (e.g. not on PATH).
// A gnuplot that exits before reading the whole script is reported through
// its exit status, never by a SIGPIPE that would kill the caller.
GnuplotRun runGnuplot(const std::string& script);

}  // namespace rowsim::plot
