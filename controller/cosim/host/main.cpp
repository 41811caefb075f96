// rowguide-host [LIBRARY.so]: hosts a rowguide.h ABI v1 controller (the
// built-in rowguide without an argument) in its own process and speaks the
// co-simulation protocol (docs/cosim-protocol.md) on stdin and stdout, so
// that rowsim's `--controller isolate:LIB.so` survives a plugin that
// crashes, hangs or exits. Diagnostics go to stderr.
#include <fcntl.h>
#include <signal.h>
#include <unistd.h>
#ifdef __linux__
#include <sys/prctl.h>
#endif

#include <cstdio>
#include <cstring>
#include <string>

#include "controller_library.h"
#include "fd_channel.h"
#include "host_session.h"

#ifndef ROWGUIDE_VERSION
#error "ROWGUIDE_VERSION must be defined by the build"
#endif

namespace {

constexpr const char* kUsage =
    "usage: rowguide-host [LIBRARY.so]\n"
    "Hosts a rowguide.h ABI v1 controller (the built-in rowguide without LIBRARY) and speaks\n"
    "the rowsim co-simulation protocol, version 1, on stdin/stdout (docs/cosim-protocol.md).\n"
    "rowsim starts it for --controller isolate:LIBRARY.so.\n";

// The protocol gets private copies of stdin and stdout; the plugin's own
// printf and reads then go to stderr and /dev/null, and cannot corrupt the
// message stream.
bool take_stdio_for_protocol(int* in_fd, int* out_fd) {
  *in_fd = fcntl(STDIN_FILENO, F_DUPFD_CLOEXEC, 3);
  *out_fd = fcntl(STDOUT_FILENO, F_DUPFD_CLOEXEC, 3);
  const int null_fd = open("/dev/null", O_RDONLY | O_CLOEXEC);
  if (*in_fd < 0 || *out_fd < 0 || null_fd < 0) return false;
  const bool ok = dup2(null_fd, STDIN_FILENO) >= 0 && dup2(STDERR_FILENO, STDOUT_FILENO) >= 0;
  close(null_fd);
  return ok;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 2 ||
      (argc == 2 && (std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0))) {
    std::fputs(kUsage, argc > 2 ? stderr : stdout);
    return argc > 2 ? 2 : 0;
  }
#ifdef __linux__
  // Should the simulator die without closing the pipe's far end (SIGKILL)
  // while a plugin hangs, the host must not live on as an orphan.
  prctl(PR_SET_PDEATHSIG, SIGKILL);
#endif
  // A simulator that went away is seen as a failed write, not as a signal.
  signal(SIGPIPE, SIG_IGN);
  int in_fd = -1;
  int out_fd = -1;
  if (!take_stdio_for_protocol(&in_fd, &out_fd)) {
    std::perror("rowguide-host: cannot set up stdin/stdout");
    return 1;
  }
  const rowguide::host::ControllerLibrary library(argc == 2 ? argv[1] : "");
  rowguide::host::FdChannel channel(in_fd, out_fd);
  return rowguide::host::serve_session(channel, library,
                                       std::string("rowguide-host ") + ROWGUIDE_VERSION);
}
