#pragma once
// A controller in another process, reached through the co-simulation
// protocol (docs/cosim-protocol.md, rowguide/cosim_protocol.h) over a byte
// stream: a child's pipes (isolate:, exec:) or a TCP connection (connect:).
// The handshake happens in the constructor; every face is one SCAN and one
// COMMAND; finish() says goodbye and lets the peer end. Whatever goes wrong
// is a ControllerFault naming the controller, the face and what happened;
// the stream's owner (the ChildProcess) kills and reaps the child.

#include <cstdint>
#include <memory>
#include <vector>

#include "rowguide/cosim_protocol.h"
#include "sim/controller_link/controller_link.hpp"
#include "sim/process/byte_stream.hpp"

namespace rowsim::controller_link {

class WireLink : public ControllerLink {
 public:
  // `transport`: what identifies the transport in summary.json, e.g.
  // {"transport": "exec", "command": ...}. Throws ControllerFault.
  WireLink(LinkSettings settings, std::unique_ptr<ByteStream> stream,
           const rowguide::cosim::Hello& hello, nlohmann::json transport);

 protected:
  rg_command exchange(const rg_scan& scan, std::uint64_t face) override;
  void goodbye(std::uint64_t faces) override;
  nlohmann::json identity() const override;

 private:
  enum class Phase { kHandshake, kFace, kGoodbye };

  // The handshake's timeout (process start-up included) or a reply's [s].
  double timeout_s() const;
  std::string timeoutKey() const;
  void send(const char* what);
  // The next frame, read before the reply timeout; an ERROR frame is a fault.
  rowguide::cosim::FrameView receive();
  [[noreturn]] void fail(const std::string& what) const;

  std::unique_ptr<ByteStream> stream_;
  nlohmann::json transport_;
  rowguide::cosim::Welcome welcome_;
  rowguide::cosim::FrameReader reader_;
  std::vector<std::uint8_t> out_;                                        // the frame being sent
  std::vector<std::uint8_t> in_ = std::vector<std::uint8_t>(64 * 1024);  // read buffer
  Phase phase_ = Phase::kHandshake;
  std::uint64_t face_ = 0;  // the face being exchanged, for messages
  double face_t_s_ = 0;
};

}  // namespace rowsim::controller_link
