#include "sim/os/forked_call.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <exception>
#include <optional>
#include <stdexcept>
#include <thread>

#include "sim/os/interruptible_wait.hpp"

namespace rowsim {
namespace {

using Clock = std::chrono::steady_clock;

// The first byte of the child's answer: what follows is a result or an error.
constexpr char kReturnedTag = 'R';
constexpr char kThrewTag = 'E';

// How long a child that has sent its whole answer may take to exit.
constexpr std::chrono::seconds kExitGrace{5};

void writeAllOrDie(int fd, const std::string& bytes) {
  const char* data = bytes.data();
  std::size_t left = bytes.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, data, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) _exit(3);  // the parent has gone; nobody reads the answer
    data += n;
    left -= static_cast<std::size_t>(n);
  }
}

[[noreturn]] void runChild(const std::function<std::string()>& work, int answer_fd) {
  for (const int crash_signal : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT}) {
    ::signal(crash_signal, SIG_DFL);
  }
  std::string answer;
  try {
    answer = kReturnedTag + work();
  } catch (const std::exception& e) {
    answer = std::string(1, kThrewTag) + e.what();
  } catch (...) {
    answer = std::string(1, kThrewTag) + "an exception that is not a std::exception";
  }
  writeAllOrDie(answer_fd, answer);
  _exit(0);
}

// Owns the forked child until it is reaped: killed and reaped on every path
// out, an exception's included.
class ForkedChild {
 public:
  explicit ForkedChild(pid_t pid) : pid_(pid) {}
  ~ForkedChild() {
    if (pid_ > 0) killAndReap();
  }
  ForkedChild(const ForkedChild&) = delete;
  ForkedChild& operator=(const ForkedChild&) = delete;

  void killAndReap() {
    ::kill(pid_, SIGKILL);
    int status = 0;
    while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
    }
    pid_ = -1;
  }
  // Reaps it if it ends before the deadline. A child that has sent its
  // answer is exiting: it is looked for again after 0.1 ms, then at twice
  // the interval, up to every 5 ms (a fixed 5 ms cost every import that).
  std::optional<ExitStatus> waitUntil(Deadline deadline) {
    std::chrono::microseconds interval{100};
    for (;;) {
      int status = 0;
      const pid_t result = ::waitpid(pid_, &status, WNOHANG);
      if (result == pid_) {
        pid_ = -1;
        return fromWaitStatus(status);
      }
      if (Clock::now() >= deadline) return std::nullopt;
      sleepUntil(std::min(deadline, Clock::now() + interval));
      interval = std::min<std::chrono::microseconds>(2 * interval, std::chrono::milliseconds(5));
    }
  }

 private:
  pid_t pid_;
};

class FileDescriptor {
 public:
  explicit FileDescriptor(int fd) : fd_(fd) {}
  ~FileDescriptor() {
    if (fd_ >= 0) ::close(fd_);
  }
  FileDescriptor(const FileDescriptor&) = delete;
  FileDescriptor& operator=(const FileDescriptor&) = delete;
  int get() const { return fd_; }

 private:
  int fd_;
};

}  // namespace

ForkedCallResult callForked(const std::function<std::string()>& work,
                            std::chrono::milliseconds time_limit) {
  const Deadline deadline = Clock::now() + time_limit;
  int ends[2] = {-1, -1};
  if (::pipe2(ends, O_CLOEXEC) != 0) {
    throw std::runtime_error(std::string("cannot create a pipe: ") + std::strerror(errno));
  }
  FileDescriptor answer_in(ends[0]);
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(ends[1]);
    throw std::runtime_error(std::string("cannot fork: ") + std::strerror(errno));
  }
  if (pid == 0) {
    ::close(ends[0]);
    runChild(work, ends[1]);
  }
  ::close(ends[1]);
  ForkedChild child(pid);

  ForkedCallResult result;
  std::string answer;
  char buffer[1 << 16];
  for (;;) {
    if (!waitForFd(answer_in.get(), POLLIN, deadline)) {
      result.outcome = ForkedCallResult::Outcome::kTimedOut;
      return result;  // ~ForkedChild kills it
    }
    const ssize_t n = ::read(answer_in.get(), buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0)
      throw std::runtime_error(std::string("cannot read a child's answer: ") +
                               std::strerror(errno));
    if (n == 0) break;
    answer.append(buffer, static_cast<std::size_t>(n));
  }
  const std::optional<ExitStatus> status = child.waitUntil(Clock::now() + kExitGrace);
  if (!status) {
    result.outcome = ForkedCallResult::Outcome::kTimedOut;
    return result;
  }
  result.status = *status;
  const bool answered = !status->signalled && status->code == 0 && !answer.empty();
  if (answered && (answer[0] == kReturnedTag || answer[0] == kThrewTag)) {
    result.outcome = answer[0] == kReturnedTag ? ForkedCallResult::Outcome::kReturned
                                               : ForkedCallResult::Outcome::kThrew;
    result.bytes = answer.substr(1);
  }
  return result;
}

}  // namespace rowsim
