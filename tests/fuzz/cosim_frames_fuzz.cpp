// Fuzz target: the co-simulation decoders (controller/include/rowguide/
// cosim_protocol.h), which a network peer feeds over connect: and a child
// over isolate: and exec:. The input is a byte stream, cut into frames by
// FrameReader as it arrives in pieces; every frame goes to every decoder.
// A ProtocolError is the only failure a decoder may show; a decoded message
// re-encodes to the very frame it came from.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "rowguide/cosim_protocol.h"
#include "tests/fuzz/fuzz_support.hpp"

namespace cosim = rowguide::cosim;

namespace {

// The frame's bytes as they came: length, type, payload.
std::vector<std::uint8_t> frameBytes(const cosim::FrameView& frame) {
  const auto length = static_cast<std::uint32_t>(frame.size + 1);
  std::vector<std::uint8_t> bytes{
      static_cast<std::uint8_t>(length), static_cast<std::uint8_t>(length >> 8),
      static_cast<std::uint8_t>(length >> 16), static_cast<std::uint8_t>(length >> 24),
      static_cast<std::uint8_t>(frame.type)};
  bytes.insert(bytes.end(), frame.payload, frame.payload + frame.size);
  return bytes;
}

template <typename Decode, typename Encode>
void roundTrip(const cosim::FrameView& frame, Decode decode, Encode encode) {
  try {
    const auto message = decode(frame);
    std::vector<std::uint8_t> again;
    encode(message, &again);
    FUZZ_REQUIRE(again == frameBytes(frame));
  } catch (const cosim::ProtocolError&) {
    // Refused with a reason: what a decoder may do.
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  cosim::FrameReader reader;
  cosim::Scan scan;
  // Fed in pieces of 1, 2, 3, ... bytes: frames split anywhere must read alike.
  std::size_t piece = 1;
  try {
    for (std::size_t at = 0; at < size; at += piece++) {
      reader.feed(data + at, std::min(piece, size - at));
      cosim::FrameView frame;
      while (reader.next(&frame)) {
        roundTrip(frame, cosim::decode_hello, cosim::append_hello);
        roundTrip(frame, cosim::decode_welcome, cosim::append_welcome);
        roundTrip(frame, cosim::decode_command, cosim::append_command);
        roundTrip(frame, cosim::decode_goodbye, cosim::append_goodbye);
        roundTrip(frame, cosim::decode_error, cosim::append_error);
        try {
          cosim::decode_scan(frame, &scan);
          std::vector<std::uint8_t> again;
          cosim::append_scan(scan.sequence, scan.view(), &again);
          FUZZ_REQUIRE(again == frameBytes(frame));
        } catch (const cosim::ProtocolError&) {
        }
      }
    }
  } catch (const cosim::ProtocolError&) {
    // A header refused at once (zero or oversized length, unknown type).
  }
  return 0;
}
