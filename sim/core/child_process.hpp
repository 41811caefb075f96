#pragma once
// A child process started without a shell, its stdin and stdout connected
// to us by pipes and its stderr passed through to ours, each line prefixed.
// It stays in rowsim's process group, so a Ctrl-C in the terminal reaches
// it too; whatever happens, the destructor ends and reaps it: it closes the
// pipes, sends SIGTERM, waits up to kTerminateGrace, then SIGKILL and
// waitpid. No zombie, no orphan.

#include <sys/types.h>

#include <atomic>
#include <chrono>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "sim/core/byte_stream.hpp"
#include "sim/core/exit_status.hpp"

namespace rowsim {

class ChildProcess : public ByteStream {
 public:
  // How long a child has after SIGTERM before it is killed.
  static constexpr std::chrono::milliseconds kTerminateGrace{500};

  // Starts argv[0] (looked up in PATH when it has no '/') with argv.
  // `stderr_prefix` opens every line of its stderr on ours, e.g. "[controller] ".
  // Throws std::runtime_error naming the program if it cannot start.
  ChildProcess(const std::vector<std::string>& argv, const std::string& stderr_prefix);
  // Ends and reaps the child (see above); never throws.
  ~ChildProcess() override;
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  StreamStatus writeAll(const std::uint8_t* data, std::size_t size, Deadline deadline) override;
  ReadResult readSome(std::uint8_t* buffer, std::size_t capacity, Deadline deadline) override;
  // Waits up to a second for the child to end and says how it did, or that
  // it closed its stdout and lives on.
  std::string describeEnd() override;

  // Closes its stdin, waits until it ends or `grace` passes, then
  // terminates it as the destructor does; poll() then says how it ended.
  void close(std::chrono::milliseconds grace) override;

  // The child sees the end of its input.
  void closeStdin();
  // How it ended, if it has (reaps it), without waiting.
  std::optional<ExitStatus> poll();
  pid_t pid() const { return pid_; }

 private:
  void passStderrThrough(int fd);
  // Waits up to `grace` (slices, interrupt-aware only if `interruptible`).
  std::optional<ExitStatus> waitFor(std::chrono::milliseconds grace, bool interruptible);
  void terminate();

  pid_t pid_ = -1;
  int stdin_fd_ = -1;   // our end of its stdin; -1 once closed
  int stdout_fd_ = -1;  // our end of its stdout
  std::string stderr_prefix_;
  std::thread stderr_thread_;
  std::atomic<bool> stop_stderr_{false};
  std::optional<ExitStatus> exit_status_;  // set once reaped
};

}  // namespace rowsim
