// A child process fed through a pipe to its stdin, with the tail of its
// stderr kept for error messages (POSIX: posix_spawn, pipes, waitpid).
#pragma once

#include <sys/types.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <thread>
#include <vector>

namespace rowsim::render {

class PipedProcess {
 public:
  struct ExitResult {
    bool succeeded = false;   // exited with status 0
    std::string status;       // e.g. "exited with status 1", "was killed by signal 9"
    std::string stderr_tail;  // the last kStderrTail_bytes it wrote to stderr
  };

  static constexpr std::size_t kStderrTail_bytes = 4096;

  // Starts `executable` (a path, not searched for) with `arguments` after
  // argv[0]; stdout goes to /dev/null. Throws std::runtime_error if it
  // cannot start.
  PipedProcess(const std::string& executable, const std::vector<std::string>& arguments);
  // Closes stdin and waits for the process, if wait() has not; never throws.
  ~PipedProcess();
  PipedProcess(const PipedProcess&) = delete;
  PipedProcess& operator=(const PipedProcess&) = delete;

  // Writes all bytes to the child's stdin, blocking while the pipe is full.
  // False if the child no longer reads (it exited): the SIGPIPE that would
  // end this whole process is kept from it.
  bool writeToStdin(const std::uint8_t* data, std::size_t size);

  // Closes stdin (the child sees end of input) and waits for it to exit.
  // Call once.
  ExitResult wait();

 private:
  void collectStderr(int fd);

  pid_t pid_ = -1;
  int stdin_fd_ = -1;  // our end of the child's stdin; -1 once closed
  std::thread stderr_reader_;
  std::string stderr_tail_;  // written by stderr_reader_ only, read after joining it
  bool waited_ = false;
};

}  // namespace rowsim::render
