#include "sim/process/child_process.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <system_error>

#include "sim/os/interrupt.hpp"
#include "sim/os/interruptible_wait.hpp"
#include "sim/process/executable_search.hpp"

extern char** environ;

namespace rowsim {
namespace {

// posix_spawn with the parent-death signal, which posix_spawn cannot set:
// fork, then in the child only async-signal-safe calls (this process has
// other threads) up to execve. `stdout_fd` -1: /dev/null. An exec that
// fails reports its errno through a close-on-exec pipe, so that the error
// is the caller's, as posix_spawn's would be. Returns 0 or an errno.
int spawnDyingWithParent(pid_t* pid, const char* program, int stdin_fd, int stdout_fd,
                         int stderr_fd, char* const argv[]) {
  int report[2];
  if (::pipe2(report, O_CLOEXEC) != 0) return errno;
  const pid_t parent = ::getpid();
  const pid_t child = ::fork();
  if (child < 0) {
    const int error = errno;
    ::close(report[0]);
    ::close(report[1]);
    return error;
  }
  if (child == 0) {
    ::close(report[0]);
    sigset_t none;
    sigemptyset(&none);
    ::sigprocmask(SIG_SETMASK, &none, nullptr);
    struct sigaction default_action {};
    default_action.sa_handler = SIG_DFL;
    ::sigaction(SIGPIPE, &default_action, nullptr);
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) ::_exit(127);  // rowsim died before the signal was armed
    int error = 0;
    const int null_fd = stdout_fd < 0 ? ::open("/dev/null", O_WRONLY) : stdout_fd;
    if (::dup2(stdin_fd, STDIN_FILENO) < 0 || ::dup2(null_fd, STDOUT_FILENO) < 0 ||
        ::dup2(stderr_fd, STDERR_FILENO) < 0) {
      error = errno;
    } else {
      ::execve(program, argv, environ);
      error = errno;
    }
    const ssize_t written = ::write(report[1], &error, sizeof error);
    (void)written;
    ::_exit(127);
  }
  ::close(report[1]);
  int error = 0;
  ssize_t n = 0;
  while ((n = ::read(report[0], &error, sizeof error)) < 0 && errno == EINTR) {
  }
  ::close(report[0]);
  if (n == static_cast<ssize_t>(sizeof error)) {  // the exec failed: reap the child
    while (::waitpid(child, nullptr, 0) < 0 && errno == EINTR) {
    }
    return error;
  }
  *pid = child;
  return 0;
}

using Clock = std::chrono::steady_clock;

void closeIfOpen(int& fd) {
  if (fd >= 0) {
    ::close(fd);
    fd = -1;
  }
}

// A write to a pipe nobody reads raises SIGPIPE, whose default action ends
// rowsim. While this lives SIGPIPE is blocked in this thread, and one that
// a write raised is taken back (unless one was pending before).
class SigpipeSuppressed {
 public:
  SigpipeSuppressed() {
    sigemptyset(&sigpipe_);
    sigaddset(&sigpipe_, SIGPIPE);
    sigset_t pending;
    sigpending(&pending);
    was_pending_ = sigismember(&pending, SIGPIPE) == 1;
    pthread_sigmask(SIG_BLOCK, &sigpipe_, &previous_);
  }
  ~SigpipeSuppressed() {
    if (raised_ && !was_pending_) {
      const timespec no_wait{0, 0};
      sigtimedwait(&sigpipe_, nullptr, &no_wait);
    }
    pthread_sigmask(SIG_SETMASK, &previous_, nullptr);
  }
  SigpipeSuppressed(const SigpipeSuppressed&) = delete;
  SigpipeSuppressed& operator=(const SigpipeSuppressed&) = delete;
  void raised() { raised_ = true; }

 private:
  sigset_t sigpipe_;
  sigset_t previous_;
  bool was_pending_ = false;
  bool raised_ = false;
};

void writeToStderr(const std::string& text) {
  const char* data = text.data();
  std::size_t left = text.size();
  while (left > 0) {
    const ssize_t n = ::write(STDERR_FILENO, data, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;
    data += n;
    left -= static_cast<std::size_t>(n);
  }
}

}  // namespace

ChildProcess::ChildProcess(const std::vector<std::string>& argv, const std::string& stderr_prefix)
    : ChildProcess(argv, ChildOutputs{ChildOutputs::Stdout::kPipe,
                                      ChildOutputs::Stderr::kPassThrough, stderr_prefix, true}) {}

ChildProcess::ChildProcess(const std::vector<std::string>& argv, const ChildOutputs& outputs)
    : outputs_(outputs) {
  if (argv.empty() || argv[0].empty()) throw std::runtime_error("cannot start an empty command");
  const std::optional<std::string> program = findExecutable(argv[0]);
  if (!program) {
    throw std::runtime_error("cannot start '" + argv[0] + "': " +
                             (argv[0].find('/') == std::string::npos
                                  ? "no executable of that name on PATH"
                                  : "no executable file at that path"));
  }
  // Close-on-exec, so that no other child inherits our ends and keeps a pipe
  // open after this child is gone.
  int in[2] = {-1, -1}, out[2] = {-1, -1}, err[2] = {-1, -1};
  if (::pipe2(in, O_CLOEXEC) != 0 || ::pipe2(out, O_CLOEXEC) != 0 || ::pipe2(err, O_CLOEXEC) != 0) {
    const std::string reason = std::strerror(errno);
    for (int* fd : {&in[0], &in[1], &out[0], &out[1], &err[0], &err[1]}) closeIfOpen(*fd);
    throw std::runtime_error("cannot create pipes for '" + argv[0] + "': " + reason);
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, in[0], STDIN_FILENO);
  if (outputs_.stdout_to == ChildOutputs::Stdout::kPipe) {
    posix_spawn_file_actions_adddup2(&actions, out[1], STDOUT_FILENO);
  } else {
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  }
  posix_spawn_file_actions_adddup2(&actions, err[1], STDERR_FILENO);
  // The child starts with no signal blocked and SIGPIPE at its default,
  // whatever this thread's state is.
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  sigset_t none, sigpipe;
  sigemptyset(&none);
  sigemptyset(&sigpipe);
  sigaddset(&sigpipe, SIGPIPE);
  posix_spawnattr_setsigmask(&attributes, &none);
  posix_spawnattr_setsigdefault(&attributes, &sigpipe);
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);

  std::vector<std::string> words = argv;
  std::vector<char*> pointers;
  for (std::string& word : words) pointers.push_back(word.data());
  pointers.push_back(nullptr);
  const int spawn_error =
      outputs_.die_with_parent
          ? spawnDyingWithParent(&pid_, program->c_str(), in[0],
                                 outputs_.stdout_to == ChildOutputs::Stdout::kPipe ? out[1] : -1,
                                 err[1], pointers.data())
          : ::posix_spawn(&pid_, program->c_str(), &actions, &attributes, pointers.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attributes);
  closeIfOpen(in[0]);
  closeIfOpen(out[1]);
  closeIfOpen(err[1]);
  if (spawn_error != 0) {
    for (int* fd : {&in[1], &out[0], &err[0]}) closeIfOpen(*fd);
    throw std::runtime_error("cannot start '" + argv[0] + "': " + std::strerror(spawn_error));
  }
  stdin_fd_ = in[1];
  stdout_fd_ = out[0];
  // Non-blocking ends: every wait is a poll with a deadline.
  for (int fd : {stdin_fd_, stdout_fd_, err[0]})
    ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) | O_NONBLOCK);
  try {
    stderr_thread_ = std::thread([this, fd = err[0]] { readStderr(fd); });
  } catch (const std::system_error& error) {
    ::close(err[0]);
    terminate();
    closeIfOpen(stdin_fd_);
    closeIfOpen(stdout_fd_);
    throw std::runtime_error("cannot start a thread for the stderr of '" + argv[0] +
                             "': " + error.what());
  }
}

ChildProcess::~ChildProcess() {
  closeStdin();
  closeIfOpen(stdout_fd_);
  terminate();
  stopReadingStderr();
}

void ChildProcess::stopReadingStderr() {
  stop_stderr_ = true;
  if (stderr_thread_.joinable()) stderr_thread_.join();
}

void ChildProcess::readStderr(int fd) {
  std::string pending;  // the current line, not yet ended
  char buffer[4096];
  bool open = true;
  while (open) {
    pollfd p{fd, POLLIN, 0};
    const int ready = ::poll(&p, 1, static_cast<int>(kWaitSlice.count()));
    const bool stopping = stop_stderr_;
    if (ready > 0 || stopping) {
      // Drain what is there; after the child is reaped, what a grandchild
      // still holding the pipe might write later is not waited for.
      for (;;) {
        const ssize_t n = ::read(fd, buffer, sizeof buffer);
        if (n > 0) {
          pending.append(buffer, static_cast<std::size_t>(n));
          continue;
        }
        if (n < 0 && errno == EINTR) continue;
        if (n == 0 || errno != EAGAIN) open = false;
        break;
      }
    }
    if (outputs_.stderr_to == ChildOutputs::Stderr::kKeepTail) {
      stderr_tail_ += pending;
      pending.clear();
      if (stderr_tail_.size() > kStderrTailBytes) {
        stderr_tail_.erase(0, stderr_tail_.size() - kStderrTailBytes);
      }
    } else {
      std::string lines;
      for (std::size_t end; (end = pending.find('\n')) != std::string::npos;
           pending.erase(0, end + 1)) {
        lines += outputs_.stderr_prefix + pending.substr(0, end + 1);
      }
      if ((!open || stopping) && !pending.empty()) {
        lines += outputs_.stderr_prefix + pending + "\n";
        pending.clear();
      }
      writeToStderr(lines);
    }
    if (stopping) break;
  }
  ::close(fd);
}

StreamStatus ChildProcess::writeAll(const std::uint8_t* data, std::size_t size, Deadline deadline) {
  if (stdin_fd_ < 0) return StreamStatus::kClosed;
  SigpipeSuppressed guard;
  while (size > 0) {
    const ssize_t written = ::write(stdin_fd_, data, size);
    if (written > 0) {
      data += written;
      size -= static_cast<std::size_t>(written);
      continue;
    }
    if (errno == EINTR) continue;
    if (errno == EPIPE) {
      guard.raised();
      return StreamStatus::kClosed;
    }
    if (errno != EAGAIN) {
      throw std::runtime_error(std::string("cannot write to the child process: ") +
                               std::strerror(errno));
    }
    if (!waitForFd(stdin_fd_, POLLOUT, deadline)) return StreamStatus::kTimedOut;
  }
  return StreamStatus::kOk;
}

ReadResult ChildProcess::readSome(std::uint8_t* buffer, std::size_t capacity, Deadline deadline) {
  for (;;) {
    const ssize_t count = ::read(stdout_fd_, buffer, capacity);
    if (count > 0) return {StreamStatus::kOk, static_cast<std::size_t>(count)};
    if (count == 0) return {StreamStatus::kClosed, 0};
    if (errno == EINTR) continue;
    if (errno != EAGAIN) {
      throw std::runtime_error(std::string("cannot read from the child process: ") +
                               std::strerror(errno));
    }
    if (!waitForFd(stdout_fd_, POLLIN, deadline)) return {StreamStatus::kTimedOut, 0};
  }
}

std::string ChildProcess::describeEnd() {
  if (const auto status = waitFor(std::chrono::seconds(1), true)) {
    return "the process " + status->describe();
  }
  return "the process closed its stdout and is still running";
}

ExitStatus ChildProcess::waitForExit() {
  closeStdin();
  for (;;) {
    if (const auto status = waitFor(kWaitSlice, true)) {
      // Everything it wrote is in the pipe now: the reader drains it and stops.
      stopReadingStderr();
      return *status;
    }
  }
}

std::string ChildProcess::stderrTail() const { return stderr_tail_; }

void ChildProcess::closeStdin() { closeIfOpen(stdin_fd_); }

void ChildProcess::close(std::chrono::milliseconds grace) {
  closeStdin();
  if (!waitFor(grace, true)) terminate();
}

std::optional<ExitStatus> ChildProcess::poll() {
  if (!exit_status_ && pid_ > 0) {
    int status = 0;
    pid_t result;
    do {
      result = ::waitpid(pid_, &status, WNOHANG);
    } while (result < 0 && errno == EINTR);
    if (result == pid_) exit_status_ = fromWaitStatus(status);
  }
  return exit_status_;
}

std::optional<ExitStatus> ChildProcess::waitFor(std::chrono::milliseconds grace,
                                                bool interruptible) {
  const Deadline deadline = Clock::now() + grace;
  // Short sleeps: a child that is ending is usually gone within a few ms.
  constexpr auto kPollInterval = std::chrono::milliseconds(2);
  for (;;) {
    if (auto status = poll()) return status;
    if (Clock::now() >= deadline) return std::nullopt;
    if (interruptible) throwIfInterrupted();
    std::this_thread::sleep_for(kPollInterval);
  }
}

void ChildProcess::terminate() {
  if (pid_ <= 0 || poll()) return;
  ::kill(pid_, SIGTERM);
  if (waitFor(kTerminateGrace, false)) return;
  ::kill(pid_, SIGKILL);
  int status = 0;
  pid_t result;
  do {
    result = ::waitpid(pid_, &status, 0);
  } while (result < 0 && errno == EINTR);
  exit_status_ = result == pid_ ? fromWaitStatus(status) : ExitStatus{true, SIGKILL};
}

}  // namespace rowsim
