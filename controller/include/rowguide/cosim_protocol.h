// cosim_protocol.h - the rowsim co-simulation wire protocol, version 1.
//
// A controller that is not loaded into rowsim's process (a child process, a
// program in another language, the implement's own computer) speaks with
// the simulator through this protocol over a byte stream: a pipe pair or a
// TCP connection. docs/cosim-protocol.md is the normative description; this
// header is its C++ codec (standard library only), used by rowsim and by
// rowguide-host.
//
// Every message is a frame:  u32 length | u8 type | payload (length - 1 bytes).
// All integers are little-endian, every double is IEEE 754 binary64
// little-endian, bit for bit, so a run is the same whichever transport
// carries it. Strings are u32 byte count + UTF-8 bytes (no terminator).
//
// A session:  simulator  HELLO ->            (version, geometry, config)
//                        <- WELCOME          (version, the controller's name)
//             then once per mirror face:
//                        SCAN ->             (what rg_scan carries)
//                        <- COMMAND          (what rg_command carries)
//             and at the end:
//                        GOODBYE ->          <- GOODBYE
// The controller may answer any message with ERROR (a text) instead; the
// simulator then ends the run and shows the text.
#ifndef ROWGUIDE_COSIM_PROTOCOL_H
#define ROWGUIDE_COSIM_PROTOCOL_H

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "rowguide/rowguide.h"

namespace rowguide::cosim {

inline constexpr std::uint32_t kProtocolVersion = 1;
// The first four payload bytes of HELLO and WELCOME: tells a protocol peer
// from a program that only happens to read stdin.
inline constexpr char kMagic[4] = {'R', 'G', 'C', 'S'};
// Bytes of a frame's header: the u32 length and the u8 type.
inline constexpr std::size_t kFrameHeaderBytes = 5;
// Largest accepted frame (length field) [bytes]. The largest scan the
// scenario ranges allow is about 12 MB; a length beyond this is garbage.
inline constexpr std::uint32_t kMaxFrameBytes = 64u << 20;
// Bytes of one sample on the wire: f64 t_s, f64 angle_rad, f64 range_m, i32 valid.
inline constexpr std::size_t kSampleBytes = 28;

enum class MessageType : std::uint8_t {
  kHello = 'H',    // simulator -> controller, first message
  kWelcome = 'W',  // controller -> simulator, answers HELLO
  kScan = 'S',     // simulator -> controller, one mirror face
  kCommand = 'C',  // controller -> simulator, answers SCAN
  kGoodbye = 'G',  // both ways: the simulator ends the session, the controller confirms
  kError = 'E',    // controller -> simulator, instead of any answer
};

// "hello", "welcome", ...; "unknown" for a value outside the enum.
const char* message_name(MessageType type);

// Handshake, simulator -> controller: the protocol version, the mirror's
// geometry and timing, and the controller's configuration string.
struct Hello {
  std::uint32_t protocol_version = kProtocolVersion;
  std::uint32_t mirror_faces = 0;    // faces of the polygon mirror [-]
  double mirror_speed_rad_s = 0.0;   // mirror angular speed [rad/s]
  double mirror_inradius_m = 0.0;    // axis-to-face distance [m]
  double face_period_s = 0.0;        // time between two faces' hand-overs: the reply budget [s]
  double sample_rate_hz = 0.0;       // laser sampling rate [Hz]
  double scan_half_angle_rad = 0.0;  // largest |angle_rad| of a sample [rad]
  double range_min_m = 0.0;          // displacement sensor's measuring range [m]
  double range_max_m = 0.0;
  double mount_height_m = 0.0;   // nominal mirror height above the soil [m]
  double reply_timeout_s = 0.0;  // the simulator gives up on a reply after this [s]
  std::string config;            // rowguide.h configuration string, key=value;...
};

// Handshake answer, controller -> simulator.
struct Welcome {
  std::uint32_t protocol_version = kProtocolVersion;
  std::string name;  // the controller's identity, recorded in summary.json
};

// One mirror face, simulator -> controller: rg_scan plus its sequence number
// (0 for the session's first scan, then +1 each).
struct Scan {
  std::uint64_t sequence = 0;
  std::uint32_t face = 0;  // rg_scan.face
  double t_s = 0.0;        // rg_scan.t_s
  std::vector<rg_sample> samples;

  // An rg_scan viewing this message's samples (valid while it lives).
  rg_scan view() const;
};

// The valve command for the scan of the same sequence number.
struct Command {
  std::uint64_t sequence = 0;
  rg_command command{};
};

struct Goodbye {
  std::uint64_t faces = 0;  // scans sent (simulator) / answered (controller) in the session
};

struct ErrorMessage {
  std::string text;  // what went wrong, one line for a person
};

// A message that breaks the protocol: bad framing, a wrong size, a wrong
// magic or version, an unknown type. what() says which and why.
class ProtocolError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Encoders: append one complete frame to `out`.
void append_hello(const Hello& hello, std::vector<std::uint8_t>* out);
void append_welcome(const Welcome& welcome, std::vector<std::uint8_t>* out);
void append_scan(std::uint64_t sequence, const rg_scan& scan, std::vector<std::uint8_t>* out);
void append_command(const Command& command, std::vector<std::uint8_t>* out);
void append_goodbye(const Goodbye& goodbye, std::vector<std::uint8_t>* out);
void append_error(const ErrorMessage& error, std::vector<std::uint8_t>* out);

// A complete frame inside a FrameReader's buffer; valid until the reader is
// next fed or asked for the next frame.
struct FrameView {
  MessageType type = MessageType::kError;
  const std::uint8_t* payload = nullptr;
  std::size_t size = 0;  // payload bytes (length - 1)
};

// Decoders: the frame's payload as a message. Throw ProtocolError when the
// frame has another type, the wrong size, a bad magic, another protocol
// version (hello, welcome) or a NUL byte in the configuration string.
Hello decode_hello(const FrameView& frame);
Welcome decode_welcome(const FrameView& frame);
// Into *scan, reusing its sample storage.
void decode_scan(const FrameView& frame, Scan* scan);
Command decode_command(const FrameView& frame);
Goodbye decode_goodbye(const FrameView& frame);
ErrorMessage decode_error(const FrameView& frame);

// Cuts a byte stream into frames. Checks each header as soon as its five
// bytes are there, so garbage is refused at once, not after waiting for a
// megabyte that never comes.
class FrameReader {
 public:
  void feed(const std::uint8_t* data, std::size_t size);
  // The next complete frame, or false when more bytes are needed. Throws
  // ProtocolError for a zero or oversized length or an unknown type.
  bool next(FrameView* frame);
  // Bytes of an incomplete frame are waiting (the peer stopped mid-message).
  bool mid_frame() const { return begin_ < buffer_.size(); }

 private:
  std::vector<std::uint8_t> buffer_;
  std::size_t begin_ = 0;  // start of the first unconsumed byte in buffer_
};

}  // namespace rowguide::cosim

#endif  // ROWGUIDE_COSIM_PROTOCOL_H
