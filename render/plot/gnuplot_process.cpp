#include "render/plot/gnuplot_process.hpp"

#include <fcntl.h>
#include <poll.h>
#include <pthread.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <vector>

extern char** environ;

namespace rowsim::plot {
namespace {

constexpr const char* kProgram = "gnuplot";

[[noreturn]] void failWithErrno(const std::string& what) {
  throw std::runtime_error("rowsim::plot: " + what + ": " + std::strerror(errno));
}

// Closes a file descriptor when it goes out of scope.
class Fd {
 public:
  explicit Fd(int fd = -1) : fd_(fd) {}
  ~Fd() { reset(); }
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  int get() const { return fd_; }
  void adopt(int fd) {
    reset();
    fd_ = fd;
  }
  void reset() {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
  }

 private:
  int fd_;
};

void openPipe(Fd& read_end, Fd& write_end) {
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) failWithErrno("cannot create a pipe for gnuplot");
  read_end.adopt(fds[0]);
  write_end.adopt(fds[1]);
}

// Blocks SIGPIPE in this thread while it lives, so that writing to a
// gnuplot that has already exited fails with EPIPE instead of killing the
// process; a SIGPIPE raised meanwhile is consumed before unblocking.
class SigpipeBlocked {
 public:
  SigpipeBlocked() {
    sigemptyset(&sigpipe_);
    sigaddset(&sigpipe_, SIGPIPE);
    sigset_t pending;
    sigpending(&pending);
    was_pending_ = sigismember(&pending, SIGPIPE) == 1;
    pthread_sigmask(SIG_BLOCK, &sigpipe_, &previous_);
  }
  ~SigpipeBlocked() {
    sigset_t pending;
    sigpending(&pending);
    if (!was_pending_ && sigismember(&pending, SIGPIPE) == 1) {
      const timespec no_wait{0, 0};
      while (sigtimedwait(&sigpipe_, nullptr, &no_wait) < 0 && errno == EINTR) {
      }
    }
    pthread_sigmask(SIG_SETMASK, &previous_, nullptr);
  }
  SigpipeBlocked(const SigpipeBlocked&) = delete;
  SigpipeBlocked& operator=(const SigpipeBlocked&) = delete;

 private:
  sigset_t sigpipe_{};
  sigset_t previous_{};
  bool was_pending_ = false;
};

// Writes `input` to `to_child` and collects `from_child` until it closes,
// alternating by poll() so that neither side can block the other on a
// full pipe.
std::string exchange(Fd& to_child, Fd& from_child, const std::string& input) {
  if (::fcntl(to_child.get(), F_SETFL, O_NONBLOCK) != 0) failWithErrno("cannot configure the pipe");
  std::string output;
  std::size_t written = 0;
  std::vector<char> buffer(1 << 16);
  if (input.empty()) to_child.reset();
  while (from_child.get() >= 0) {
    pollfd fds[2] = {{from_child.get(), POLLIN, 0}, {to_child.get(), POLLOUT, 0}};
    const nfds_t count = to_child.get() >= 0 ? 2 : 1;
    if (::poll(fds, count, -1) < 0) {
      if (errno == EINTR) continue;
      failWithErrno("cannot wait for gnuplot");
    }
    if (count == 2 && (fds[1].revents & (POLLOUT | POLLERR | POLLHUP))) {
      const ssize_t n = ::write(to_child.get(), input.data() + written, input.size() - written);
      if (n > 0) written += static_cast<std::size_t>(n);
      // EPIPE: gnuplot stopped reading (it exited); its status tells why.
      if ((n < 0 && errno != EAGAIN && errno != EINTR) || written == input.size()) {
        to_child.reset();
      }
    }
    if (fds[0].revents & (POLLIN | POLLERR | POLLHUP)) {
      const ssize_t n = ::read(from_child.get(), buffer.data(), buffer.size());
      if (n > 0) {
        output.append(buffer.data(), static_cast<std::size_t>(n));
      } else if (n == 0 || (errno != EAGAIN && errno != EINTR)) {
        from_child.reset();
      }
    }
  }
  return output;
}

}  // namespace

bool gnuplotAvailable() {
  const char* path_env = std::getenv("PATH");
  const std::string path = path_env ? path_env : "/bin:/usr/bin";
  std::size_t begin = 0;
  while (begin <= path.size()) {
    const std::size_t end = std::min(path.find(':', begin), path.size());
    const std::string dir = end > begin ? path.substr(begin, end - begin) : ".";
    const std::string candidate = dir + "/" + kProgram;
    struct stat info {};
    if (::stat(candidate.c_str(), &info) == 0 && S_ISREG(info.st_mode) &&
        ::access(candidate.c_str(), X_OK) == 0) {
      return true;
    }
    begin = end + 1;
  }
  return false;
}

GnuplotRun runGnuplot(const std::string& script) {
  Fd stdin_read, stdin_write, output_read, output_write;
  openPipe(stdin_read, stdin_write);
  openPipe(output_read, output_write);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, stdin_read.get(), STDIN_FILENO);
  posix_spawn_file_actions_adddup2(&actions, output_write.get(), STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&actions, output_write.get(), STDERR_FILENO);
  char* argv[] = {const_cast<char*>(kProgram), nullptr};
  pid_t pid = 0;
  const int spawn_error = ::posix_spawnp(&pid, kProgram, &actions, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawn_error != 0) {
    throw std::runtime_error(std::string("rowsim::plot: cannot start gnuplot (") +
                             std::strerror(spawn_error) +
                             "); install gnuplot-nox and put it on PATH");
  }
  // The child holds its own copies; ours must close, or the pipes never
  // report end-of-file.
  stdin_read.reset();
  output_write.reset();

  const auto reap = [pid] {
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0) {
      if (errno != EINTR) failWithErrno("cannot wait for gnuplot to exit");
    }
    return status;
  };
  std::string output;
  try {
    const SigpipeBlocked no_sigpipe;
    output = exchange(stdin_write, output_read, script);
  } catch (...) {
    // Closing both pipes ends a gnuplot still waiting on them; then reap it
    // so that no zombie is left behind.
    stdin_write.reset();
    output_read.reset();
    reap();
    throw;
  }
  const int status = reap();
  const int exit_status = WIFEXITED(status)     ? WEXITSTATUS(status)
                          : WIFSIGNALED(status) ? 128 + WTERMSIG(status)
                                                : -1;
  return GnuplotRun{exit_status, output};
}

}  // namespace rowsim::plot
