// Framing: u32 length (type byte + payload), u8 type, payload.
#include <cstdio>

#include "rowguide/cosim_protocol.h"

namespace rowguide::cosim {
namespace {

bool known_type(std::uint8_t type) {
  switch (static_cast<MessageType>(type)) {
    case MessageType::kHello:
    case MessageType::kWelcome:
    case MessageType::kScan:
    case MessageType::kCommand:
    case MessageType::kGoodbye:
    case MessageType::kError:
      return true;
  }
  return false;
}

std::string type_text(std::uint8_t type) {
  char text[16];
  std::snprintf(text, sizeof text, "0x%02x", static_cast<unsigned>(type));
  return text;
}

}  // namespace

void FrameReader::feed(const std::uint8_t* data, std::size_t size) {
  // Drop what earlier frames consumed before growing the buffer, so it
  // stays about one frame long.
  if (begin_ > 0) {
    buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(begin_));
    begin_ = 0;
  }
  buffer_.insert(buffer_.end(), data, data + size);
}

bool FrameReader::next(FrameView* frame) {
  const std::size_t available = buffer_.size() - begin_;
  if (available < kFrameHeaderBytes) return false;
  const std::uint8_t* header = buffer_.data() + begin_;
  const std::uint32_t length =
      static_cast<std::uint32_t>(header[0]) | static_cast<std::uint32_t>(header[1]) << 8 |
      static_cast<std::uint32_t>(header[2]) << 16 | static_cast<std::uint32_t>(header[3]) << 24;
  if (length == 0) throw ProtocolError("a frame of length 0 (every frame has a type byte)");
  if (length > kMaxFrameBytes) {
    throw ProtocolError("a frame length of " + std::to_string(length) +
                        " bytes exceeds the limit of " + std::to_string(kMaxFrameBytes) +
                        " (not a protocol message?)");
  }
  if (!known_type(header[4])) {
    throw ProtocolError("unknown message type " + type_text(header[4]));
  }
  if (available < 4 + static_cast<std::size_t>(length)) return false;
  frame->type = static_cast<MessageType>(header[4]);
  frame->payload = header + kFrameHeaderBytes;
  frame->size = length - 1;
  begin_ += 4 + static_cast<std::size_t>(length);
  return true;
}

}  // namespace rowguide::cosim
