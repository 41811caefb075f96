#include "render/video/piped_process.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <ctime>
#include <stdexcept>
#include <system_error>

extern char** environ;

namespace rowsim::render {
namespace {

void closeIfOpen(int& fd) {
  if (fd >= 0) {
    ::close(fd);
    fd = -1;
  }
}

std::string describe(int wait_status) {
  if (WIFEXITED(wait_status)) {
    return "exited with status " + std::to_string(WEXITSTATUS(wait_status));
  }
  if (WIFSIGNALED(wait_status)) {
    return "was killed by signal " + std::to_string(WTERMSIG(wait_status));
  }
  return "ended with wait status " + std::to_string(wait_status);
}

}  // namespace

PipedProcess::PipedProcess(const std::string& executable,
                           const std::vector<std::string>& arguments) {
  // Close-on-exec, so that no other child (another encoder's ffmpeg) holds
  // our write end open and keeps this child from ever seeing end of input.
  int stdin_pipe[2] = {-1, -1};
  int stderr_pipe[2] = {-1, -1};
  if (::pipe2(stdin_pipe, O_CLOEXEC) != 0 || ::pipe2(stderr_pipe, O_CLOEXEC) != 0) {
    const std::string reason = std::strerror(errno);
    for (int* fd : {&stdin_pipe[0], &stdin_pipe[1], &stderr_pipe[0], &stderr_pipe[1]}) {
      closeIfOpen(*fd);
    }
    throw std::runtime_error("cannot create pipes for '" + executable + "': " + reason);
  }

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, stdin_pipe[0], STDIN_FILENO);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, stderr_pipe[1], STDERR_FILENO);
  std::vector<std::string> argv_strings{executable};
  argv_strings.insert(argv_strings.end(), arguments.begin(), arguments.end());
  std::vector<char*> argv;
  for (std::string& argument : argv_strings) {
    argv.push_back(argument.data());
  }
  argv.push_back(nullptr);
  const int spawn_error =
      ::posix_spawn(&pid_, executable.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  // The child has its own copies of these ends now.
  closeIfOpen(stdin_pipe[0]);
  closeIfOpen(stderr_pipe[1]);
  if (spawn_error != 0) {
    closeIfOpen(stdin_pipe[1]);
    closeIfOpen(stderr_pipe[0]);
    throw std::runtime_error("cannot start '" + executable + "': " + std::strerror(spawn_error));
  }
  stdin_fd_ = stdin_pipe[1];
  // The child's stderr must be drained while it runs, or a chatty child
  // would block once the pipe is full.
  try {
    stderr_reader_ = std::thread([this, fd = stderr_pipe[0]] { collectStderr(fd); });
  } catch (const std::system_error& error) {
    closeIfOpen(stderr_pipe[0]);
    wait();
    throw std::runtime_error("cannot start a thread to read the stderr of '" + executable +
                             "': " + error.what());
  }
}

PipedProcess::~PipedProcess() {
  if (!waited_) {
    wait();
  }
}

void PipedProcess::collectStderr(int fd) {
  char buffer[1024];
  for (;;) {
    const ssize_t count = ::read(fd, buffer, sizeof(buffer));
    if (count > 0) {
      stderr_tail_.append(buffer, static_cast<std::size_t>(count));
      if (stderr_tail_.size() > 2 * kStderrTail_bytes) {
        stderr_tail_.erase(0, stderr_tail_.size() - kStderrTail_bytes);
      }
    } else if (count == 0 || errno != EINTR) {
      break;
    }
  }
  ::close(fd);
  if (stderr_tail_.size() > kStderrTail_bytes) {
    stderr_tail_.erase(0, stderr_tail_.size() - kStderrTail_bytes);
  }
}

bool PipedProcess::writeToStdin(const std::uint8_t* data, std::size_t size) {
  if (stdin_fd_ < 0) {
    return false;
  }
  // A write to a pipe nobody reads raises SIGPIPE, whose default action ends
  // the process. Block it in this thread for the write, and take back a
  // SIGPIPE the write raised (unless one was pending before).
  sigset_t sigpipe;
  sigemptyset(&sigpipe);
  sigaddset(&sigpipe, SIGPIPE);
  sigset_t pending;
  sigpending(&pending);
  const bool sigpipe_was_pending = sigismember(&pending, SIGPIPE) == 1;
  sigset_t previous_mask;
  pthread_sigmask(SIG_BLOCK, &sigpipe, &previous_mask);

  int write_error = 0;
  while (size > 0) {
    const ssize_t written = ::write(stdin_fd_, data, size);
    if (written < 0) {
      if (errno == EINTR) {
        continue;
      }
      write_error = errno;
      break;
    }
    data += written;
    size -= static_cast<std::size_t>(written);
  }
  if (write_error == EPIPE && !sigpipe_was_pending) {
    const timespec no_wait{0, 0};
    sigtimedwait(&sigpipe, nullptr, &no_wait);
  }
  pthread_sigmask(SIG_SETMASK, &previous_mask, nullptr);
  return write_error == 0;
}

PipedProcess::ExitResult PipedProcess::wait() {
  waited_ = true;
  closeIfOpen(stdin_fd_);
  int wait_status = 0;
  pid_t result = 0;
  do {
    result = ::waitpid(pid_, &wait_status, 0);
  } while (result < 0 && errno == EINTR);
  const int wait_error = errno;
  // The child is gone, so its stderr is at end of file and the reader ends.
  if (stderr_reader_.joinable()) {
    stderr_reader_.join();
  }
  ExitResult exit_result;
  if (result < 0) {
    exit_result.status = std::string("could not be waited for: ") + std::strerror(wait_error);
  } else {
    exit_result.succeeded = WIFEXITED(wait_status) && WEXITSTATUS(wait_status) == 0;
    exit_result.status = describe(wait_status);
  }
  exit_result.stderr_tail = stderr_tail_;
  return exit_result;
}

}  // namespace rowsim::render
