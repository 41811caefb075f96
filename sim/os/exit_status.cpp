#include "sim/os/exit_status.hpp"

#include <sys/wait.h>

#include <cstring>

namespace rowsim {

std::string ExitStatus::describe() const {
  if (signalled) {
    return "was killed by signal " + std::to_string(code) + " (" + strsignal(code) + ")";
  }
  return "exited with status " + std::to_string(code);
}

ExitStatus fromWaitStatus(int status) {
  ExitStatus exit;
  exit.signalled = WIFSIGNALED(status);
  exit.code = exit.signalled ? WTERMSIG(status) : WEXITSTATUS(status);
  return exit;
}

}  // namespace rowsim
