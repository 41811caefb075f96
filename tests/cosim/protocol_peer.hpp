#pragma once
// A test's side of a co-simulation session with a child that speaks the
// protocol (rowguide-host, the C client): frames written to its stdin, its
// replies read from its stdout.

#include <gtest/gtest.h>

#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

#include "rowguide/cosim_protocol.h"
#include "sim/process/child_process.hpp"

namespace rowsim {
namespace cosim = rowguide::cosim;

using Clock = std::chrono::steady_clock;

inline Deadline soon() { return Clock::now() + std::chrono::seconds(10); }

// A test's side of a session with a child speaking the protocol.
class Peer {
 public:
  // `stderr_prefix` opens each line of the child's stderr, passed through.
  explicit Peer(std::vector<std::string> argv,
                const std::string& stderr_prefix = "[rowguide-host] ")
      : child_(argv, stderr_prefix) {}

  void send(const std::vector<std::uint8_t>& bytes) {
    ASSERT_EQ(child_.writeAll(bytes.data(), bytes.size(), soon()), StreamStatus::kOk);
  }
  // The next frame, or a frame of type kError with an empty payload when
  // the stream ended.
  cosim::FrameView receive() {
    cosim::FrameView frame;
    while (!reader_.next(&frame)) {
      std::uint8_t buffer[4096];
      const ReadResult r = child_.readSome(buffer, sizeof buffer, soon());
      if (r.status != StreamStatus::kOk) return {cosim::MessageType::kError, nullptr, 0};
      reader_.feed(buffer, r.bytes);
    }
    return frame;
  }
  std::string receiveError() {
    const cosim::FrameView frame = receive();
    if (frame.type != cosim::MessageType::kError || frame.payload == nullptr) return "(none)";
    return cosim::decode_error(frame).text;
  }
  ChildProcess& child() { return child_; }

 private:
  ChildProcess child_;
  cosim::FrameReader reader_;
};

inline std::vector<std::uint8_t> helloFor(const std::string& config) {
  cosim::Hello hello;
  hello.mirror_faces = 6;
  hello.face_period_s = 60.0 / 140.0 / 6.0;
  hello.mount_height_m = 0.4;
  hello.config = config;
  std::vector<std::uint8_t> bytes;
  cosim::append_hello(hello, &bytes);
  return bytes;
}

}  // namespace rowsim
