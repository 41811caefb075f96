#pragma once
// How a child process ended, as waitpid(2) reports it, in words.

#include <string>

namespace rowsim {

struct ExitStatus {
  bool signalled = false;  // killed by a signal, else exited
  int code = 0;            // exit status, or the signal's number

  // "exited with status 3", "was killed by signal 11 (Segmentation fault)".
  std::string describe() const;
};

// From the status word waitpid(2) fills in for a child that has ended.
ExitStatus fromWaitStatus(int status);

}  // namespace rowsim
