#pragma once
// A two-way byte stream to a peer process (a child's stdin/stdout, a TCP
// connection), with every blocking wait bounded by a deadline and
// interruptible (sim/os/interruptible_wait.hpp), so SIGINT/SIGTERM end
// them promptly.

#include <cstddef>
#include <cstdint>
#include <string>

#include "sim/os/interruptible_wait.hpp"

namespace rowsim {

enum class StreamStatus {
  kOk,        // bytes moved
  kClosed,    // end of file / the peer no longer reads
  kTimedOut,  // the deadline passed first
};

struct ReadResult {
  StreamStatus status = StreamStatus::kOk;
  std::size_t bytes = 0;  // > 0 when status is kOk
};

class ByteStream {
 public:
  virtual ~ByteStream() = default;

  // Writes every byte before the deadline. kClosed when the peer is gone
  // (never a SIGPIPE). Throws Interrupted, or std::runtime_error on an
  // unexpected system error.
  virtual StreamStatus writeAll(const std::uint8_t* data, std::size_t size, Deadline deadline) = 0;
  // Reads what is there, waiting for at least one byte until the deadline.
  virtual ReadResult readSome(std::uint8_t* buffer, std::size_t capacity, Deadline deadline) = 0;
  // After kClosed: how the peer ended, as a phrase ("the controller process
  // was killed by signal 11 (Segmentation fault)"); may wait briefly to
  // learn it.
  virtual std::string describeEnd() = 0;
  // Ends our side in order and gives the peer up to `grace` to end by
  // itself (a child: stdin closed, waited for, terminated after the grace).
  virtual void close(std::chrono::milliseconds grace) = 0;
};

}  // namespace rowsim
