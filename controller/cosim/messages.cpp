// Encoding and decoding of the protocol's six messages (layouts in
// docs/cosim-protocol.md; the field order here is the byte order there).
#include <cstring>

#include "byte_order.h"
#include "rowguide/cosim_protocol.h"

namespace rowguide::cosim {
namespace {

// Appends one frame: the header with the length patched in once `body` has
// written the payload.
template <typename Body>
void append_frame(MessageType type, std::vector<std::uint8_t>* out, Body body) {
  const std::size_t start = out->size();
  ByteWriter writer(out);
  writer.u32(0);
  writer.u8(static_cast<std::uint8_t>(type));
  body(writer);
  const std::uint64_t length = out->size() - start - 4;
  if (length > kMaxFrameBytes) {
    out->resize(start);
    throw ProtocolError(std::string(message_name(type)) + ": " + std::to_string(length) +
                        " bytes exceed the frame limit of " + std::to_string(kMaxFrameBytes));
  }
  for (int i = 0; i < 4; ++i) (*out)[start + i] = static_cast<std::uint8_t>(length >> (8 * i));
}

// "a hello", "an error".
std::string with_article(MessageType type) {
  const std::string name = message_name(type);
  return (name[0] == 'e' || name[0] == 'u' ? "an " : "a ") + name;
}

ByteReader reader_for(const FrameView& frame, MessageType expected) {
  if (frame.type != expected) {
    throw ProtocolError(std::string("expected ") + with_article(expected) + " message, got " +
                        with_article(frame.type) + " message");
  }
  return ByteReader(frame.payload, frame.size, message_name(expected));
}

// The magic and the version that open HELLO and WELCOME.
std::uint32_t read_preamble(ByteReader& reader, const char* message) {
  char magic[4];
  reader.bytes(magic, sizeof magic);
  if (std::memcmp(magic, kMagic, sizeof magic) != 0) {
    throw ProtocolError(std::string(message) + ": the magic is not 'RGCS': not a rowsim peer");
  }
  const std::uint32_t version = reader.u32();
  if (version != kProtocolVersion) {
    throw ProtocolError(std::string(message) + ": protocol version " + std::to_string(version) +
                        " is not supported; this side speaks version " +
                        std::to_string(kProtocolVersion));
  }
  return version;
}

}  // namespace

const char* message_name(MessageType type) {
  switch (type) {
    case MessageType::kHello:
      return "hello";
    case MessageType::kWelcome:
      return "welcome";
    case MessageType::kScan:
      return "scan";
    case MessageType::kCommand:
      return "command";
    case MessageType::kGoodbye:
      return "goodbye";
    case MessageType::kError:
      return "error";
  }
  return "unknown";
}

rg_scan Scan::view() const {
  return {samples.data(), static_cast<std::uint32_t>(samples.size()), face, t_s};
}

void append_hello(const Hello& hello, std::vector<std::uint8_t>* out) {
  append_frame(MessageType::kHello, out, [&](ByteWriter& w) {
    w.bytes(kMagic, sizeof kMagic);
    w.u32(hello.protocol_version);
    w.u32(hello.mirror_faces);
    w.f64(hello.mirror_speed_rad_s);
    w.f64(hello.mirror_inradius_m);
    w.f64(hello.face_period_s);
    w.f64(hello.sample_rate_hz);
    w.f64(hello.scan_half_angle_rad);
    w.f64(hello.range_min_m);
    w.f64(hello.range_max_m);
    w.f64(hello.mount_height_m);
    w.f64(hello.reply_timeout_s);
    w.text(hello.config);
  });
}

void append_welcome(const Welcome& welcome, std::vector<std::uint8_t>* out) {
  append_frame(MessageType::kWelcome, out, [&](ByteWriter& w) {
    w.bytes(kMagic, sizeof kMagic);
    w.u32(welcome.protocol_version);
    w.text(welcome.name);
  });
}

void append_scan(std::uint64_t sequence, const rg_scan& scan, std::vector<std::uint8_t>* out) {
  out->reserve(out->size() + kFrameHeaderBytes + 24 + kSampleBytes * scan.count);
  append_frame(MessageType::kScan, out, [&](ByteWriter& w) {
    w.u64(sequence);
    w.u32(scan.face);
    w.f64(scan.t_s);
    w.u32(scan.count);
    for (std::uint32_t i = 0; i < scan.count; ++i) {
      const rg_sample& s = scan.samples[i];
      w.f64(s.t_s);
      w.f64(s.angle_rad);
      w.f64(s.range_m);
      w.i32(s.valid);
    }
  });
}

void append_command(const Command& command, std::vector<std::uint8_t>* out) {
  append_frame(MessageType::kCommand, out, [&](ByteWriter& w) {
    w.u64(command.sequence);
    w.f64(command.command.voltage_v);
    w.f64(command.command.target_y_m);
    w.i32(command.command.target_found);
  });
}

void append_goodbye(const Goodbye& goodbye, std::vector<std::uint8_t>* out) {
  append_frame(MessageType::kGoodbye, out, [&](ByteWriter& w) { w.u64(goodbye.faces); });
}

void append_error(const ErrorMessage& error, std::vector<std::uint8_t>* out) {
  append_frame(MessageType::kError, out, [&](ByteWriter& w) { w.text(error.text); });
}

Hello decode_hello(const FrameView& frame) {
  ByteReader r = reader_for(frame, MessageType::kHello);
  Hello hello;
  hello.protocol_version = read_preamble(r, "hello");
  hello.mirror_faces = r.u32();
  hello.mirror_speed_rad_s = r.f64();
  hello.mirror_inradius_m = r.f64();
  hello.face_period_s = r.f64();
  hello.sample_rate_hz = r.f64();
  hello.scan_half_angle_rad = r.f64();
  hello.range_min_m = r.f64();
  hello.range_max_m = r.f64();
  hello.mount_height_m = r.f64();
  hello.reply_timeout_s = r.f64();
  hello.config = r.text();
  r.expect_end();
  // rg_create takes a C string: a NUL would silently cut the configuration.
  if (hello.config.find('\0') != std::string::npos) {
    throw ProtocolError("hello: the configuration string contains a NUL byte");
  }
  return hello;
}

Welcome decode_welcome(const FrameView& frame) {
  ByteReader r = reader_for(frame, MessageType::kWelcome);
  Welcome welcome;
  welcome.protocol_version = read_preamble(r, "welcome");
  welcome.name = r.text();
  r.expect_end();
  return welcome;
}

void decode_scan(const FrameView& frame, Scan* scan) {
  ByteReader r = reader_for(frame, MessageType::kScan);
  scan->sequence = r.u64();
  scan->face = r.u32();
  scan->t_s = r.f64();
  const std::uint32_t count = r.u32();
  if (r.remaining() != kSampleBytes * static_cast<std::size_t>(count)) {
    throw ProtocolError("scan: " + std::to_string(count) + " samples announced (" +
                        std::to_string(kSampleBytes * static_cast<std::size_t>(count)) +
                        " bytes) but " + std::to_string(r.remaining()) + " bytes follow");
  }
  scan->samples.resize(count);
  for (rg_sample& s : scan->samples) {
    s.t_s = r.f64();
    s.angle_rad = r.f64();
    s.range_m = r.f64();
    s.valid = r.i32();
  }
}

Command decode_command(const FrameView& frame) {
  ByteReader r = reader_for(frame, MessageType::kCommand);
  Command command;
  command.sequence = r.u64();
  command.command.voltage_v = r.f64();
  command.command.target_y_m = r.f64();
  command.command.target_found = r.i32();
  r.expect_end();
  return command;
}

Goodbye decode_goodbye(const FrameView& frame) {
  ByteReader r = reader_for(frame, MessageType::kGoodbye);
  Goodbye goodbye;
  goodbye.faces = r.u64();
  r.expect_end();
  return goodbye;
}

ErrorMessage decode_error(const FrameView& frame) {
  ByteReader r = reader_for(frame, MessageType::kError);
  ErrorMessage error;
  error.text = r.text();
  r.expect_end();
  return error;
}

}  // namespace rowguide::cosim
