#include "sim/app/pipeline/watched_run.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <stdexcept>

#include "sim/app/files/output_folder.hpp"
#include "sim/os/interrupt.hpp"

namespace rowsim::app {
namespace {

// The write end of the pipe to the watcher, in the watched child; -1 elsewhere.
int g_report_fd = -1;

// One report: what happened, and the exit code that goes with it.
struct Report {
  char kind;  // 'C': the output is committed; 'E': the run ends normally
  std::int32_t exit_code;
};

void sendReport(char kind, int exit_code) {
  if (g_report_fd < 0) return;
  const Report r{kind, static_cast<std::int32_t>(exit_code)};
  // A pipe write of a few bytes is atomic; a watcher that is gone no longer cares.
  const ssize_t written = ::write(g_report_fd, &r, sizeof r);
  (void)written;
}

// How often the watcher looks at the interrupt flag while the child runs [ms].
constexpr int kPollInterval_ms = 20;

}  // namespace

void reportCommitted(int exit_code) { sendReport('C', exit_code); }

int runWatched(const std::string& controller, const std::filesystem::path& out,
               const std::function<int()>& body) {
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) {
    throw std::runtime_error(std::string("cannot watch the run (pipe: ") + std::strerror(errno) +
                             ")");
  }
  std::cout.flush();
  std::fflush(nullptr);  // nothing buffered is written twice
  const pid_t child = ::fork();
  if (child < 0) {
    throw std::runtime_error(std::string("cannot watch the run (fork: ") + std::strerror(errno) +
                             ")");
  }
  if (child == 0) {
    ::close(fds[0]);
    g_report_fd = fds[1];
    int code = 2;
    try {
      code = body();
    } catch (const Interrupted& e) {
      sendReport('E', e.exitCode());  // main says what was interrupted
      throw;
    } catch (...) {
      sendReport('E', 2);  // main prints the error
      throw;
    }
    sendReport('E', code);
    return code;  // main's own ending: stdout checked, destructors and exit handlers run
  }
  ::close(fds[1]);
  bool committed = false;
  bool ended = false;
  int reported = 2;
  Report r{};
  std::size_t have = 0;
  int forwarded = 0;
  for (;;) {
    if (const int s = interruptSignal(); s != 0 && s != forwarded) {
      ::kill(child, s);
      forwarded = s;
    }
    pollfd p{fds[0], POLLIN, 0};
    const int ready = ::poll(&p, 1, kPollInterval_ms);
    if (ready < 0 && errno == EINTR) continue;
    if (ready <= 0) continue;
    const ssize_t n = ::read(fds[0], reinterpret_cast<char*>(&r) + have, sizeof r - have);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;  // the child is gone (or closed the pipe)
    have += static_cast<std::size_t>(n);
    if (have < sizeof r) continue;
    have = 0;
    if (r.kind == 'C') committed = true, reported = r.exit_code;
    if (r.kind == 'E') ended = true, reported = r.exit_code;
  }
  ::close(fds[0]);
  int status = 0;
  while (::waitpid(child, &status, 0) < 0 && errno == EINTR) {
  }
  const bool exited = WIFEXITED(status);
  if (ended && exited) return WEXITSTATUS(status);  // its own code (2 when stdout failed)
  if (const int s = interruptSignal()) throw Interrupted(s);
  const std::string how = exited ? "exit status " + std::to_string(WEXITSTATUS(status))
                                 : std::string("signal ") + strsignal(WTERMSIG(status));
  if (committed) {
    std::cerr << "rowsim: controller " << controller << " ended the run's process (" << how
              << ") after its results were complete in " << out.string() << ": they are kept\n";
    return reported;
  }
  // The child's own crash or exit report has said what ran; an exit status
  // of 0 without results is the one that could pass for success.
  if (exited && WEXITSTATUS(status) == 0) {
    std::cerr << "rowsim: controller " << controller << " ended the run's process (" << how
              << ") before its results were written; no results\n";
  }
  OutputFolder::removeStalePartials(std::filesystem::absolute(out).lexically_normal());
  return 2;
}

}  // namespace rowsim::app
