#pragma once
// A child process started without a shell (argv[0] looked up in PATH by
// findExecutable), its stdin a pipe from us; its stdout a pipe to us or
// /dev/null; its stderr passed through to ours, each line prefixed, or kept
// (its last kStderrTailBytes) for an error message. It stays in rowsim's
// process group, so a Ctrl-C in the terminal reaches it too; whatever
// happens, the destructor ends and reaps it: it closes the pipes, sends
// SIGTERM, waits up to kTerminateGrace, then SIGKILL and waitpid. No
// zombie, no orphan. Serves the co-simulation's child controllers, ffmpeg
// and gnuplot.

#include <sys/types.h>

#include <atomic>
#include <chrono>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "sim/os/exit_status.hpp"
#include "sim/process/byte_stream.hpp"

namespace rowsim {

// Where a child's stdout and stderr go.
struct ChildOutputs {
  enum class Stdout { kPipe, kDiscard };
  enum class Stderr { kPassThrough, kKeepTail };
  Stdout stdout_to = Stdout::kPipe;         // kPipe: read it with readSome
  Stderr stderr_to = Stderr::kPassThrough;  // kKeepTail: read it with stderrTail
  std::string stderr_prefix;                // kPassThrough: opens each line on ours
  // The child is killed (SIGKILL) when this process dies, however it dies:
  // a controller that hangs must not outlive a rowsim killed with SIGKILL
  // (prctl PR_SET_PDEATHSIG, set between fork and exec). Only for children
  // started from the main thread, which lives as long as the process: the
  // kernel sends the signal when the starting thread ends.
  bool die_with_parent = false;
};

class ChildProcess : public ByteStream {
 public:
  // How long a child has after SIGTERM before it is killed.
  static constexpr std::chrono::milliseconds kTerminateGrace{500};
  // How much of its stderr a kKeepTail child keeps: enough for the error
  // messages of ffmpeg or gnuplot [bytes].
  static constexpr std::size_t kStderrTailBytes = 8192;

  // Starts argv[0] (looked up in PATH when it has no '/') with argv.
  // Throws std::runtime_error naming the program if it is not found or
  // cannot start.
  ChildProcess(const std::vector<std::string>& argv, const ChildOutputs& outputs);
  // Stdout a pipe; `stderr_prefix` opens every line of its stderr on ours,
  // e.g. "[controller] "; the child dies with this process (a controller).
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

  // Closes its stdin and waits, however long it takes (interruptible:
  // throws Interrupted), until it ends and its stderr is read to the end.
  ExitStatus waitForExit();
  // The last kStderrTailBytes of its stderr (kKeepTail); complete once
  // waitForExit has returned.
  std::string stderrTail() const;

  // The child sees the end of its input.
  void closeStdin();
  // How it ended, if it has (reaps it), without waiting.
  std::optional<ExitStatus> poll();
  pid_t pid() const { return pid_; }

 private:
  void readStderr(int fd);
  void stopReadingStderr();
  // Waits up to `grace` (slices, interrupt-aware only if `interruptible`).
  std::optional<ExitStatus> waitFor(std::chrono::milliseconds grace, bool interruptible);
  void terminate();

  pid_t pid_ = -1;
  int stdin_fd_ = -1;   // our end of its stdin; -1 once closed
  int stdout_fd_ = -1;  // our end of its stdout
  ChildOutputs outputs_;
  std::string stderr_tail_;  // kKeepTail: written by stderr_thread_, read once it is joined
  std::thread stderr_thread_;
  std::atomic<bool> stop_stderr_{false};
  std::optional<ExitStatus> exit_status_;  // set once reaped
};

}  // namespace rowsim
