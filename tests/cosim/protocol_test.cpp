// The co-simulation protocol's codec (rowguide/cosim_protocol.h): every
// message survives encoding bit for bit, the byte layout is the one
// docs/cosim-protocol.md specifies, framing copes with any split of the
// stream, and every malformed frame or message is refused with a reason.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "rowguide/cosim_protocol.h"

namespace cosim = rowguide::cosim;

namespace {

using Bytes = std::vector<std::uint8_t>;

// The single frame in `bytes`, which must hold exactly one.
cosim::FrameView onlyFrame(cosim::FrameReader& reader, const Bytes& bytes) {
  reader.feed(bytes.data(), bytes.size());
  cosim::FrameView frame;
  EXPECT_TRUE(reader.next(&frame));
  cosim::FrameView none;
  EXPECT_FALSE(reader.next(&none));
  return frame;
}

std::uint64_t bits(double value) {
  std::uint64_t b;
  std::memcpy(&b, &value, sizeof b);
  return b;
}

// A frame with the given type byte and payload, framed by hand.
Bytes rawFrame(std::uint8_t type, const Bytes& payload) {
  const std::uint32_t length = static_cast<std::uint32_t>(payload.size() + 1);
  Bytes out(5 + payload.size());
  for (int i = 0; i < 4; ++i) out[i] = static_cast<std::uint8_t>(length >> (8 * i));
  out[4] = type;
  std::copy(payload.begin(), payload.end(), out.begin() + 5);
  return out;
}

Bytes payloadOf(const Bytes& frame) { return Bytes(frame.begin() + 5, frame.end()); }

// Decoding the frame throws a ProtocolError whose message contains `needle`.
template <typename Decode>
void expectRefused(const Bytes& bytes, Decode decode, const std::string& needle) {
  cosim::FrameReader reader;
  reader.feed(bytes.data(), bytes.size());
  try {
    cosim::FrameView frame;
    ASSERT_TRUE(reader.next(&frame));
    decode(frame);
    ADD_FAILURE() << "accepted; expected a refusal mentioning '" << needle << "'";
  } catch (const cosim::ProtocolError& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

cosim::Hello sampleHello() {
  cosim::Hello hello;
  hello.mirror_faces = 6;
  hello.mirror_speed_rad_s = 14.660765716752369;
  hello.mirror_inradius_m = 0.025;
  hello.face_period_s = 60.0 / 140.0 / 6.0;
  hello.sample_rate_hz = 2000;
  hello.scan_half_angle_rad = 0.4886921905584123;
  hello.range_min_m = 0.25;
  hello.range_max_m = 0.75;
  hello.mount_height_m = 0.4;
  hello.reply_timeout_s = 5;
  hello.config = "mode=row;deadband_mm=10";
  return hello;
}

TEST(Protocol, HelloSurvivesEncodingBitForBit) {
  const cosim::Hello sent = sampleHello();
  Bytes bytes;
  cosim::append_hello(sent, &bytes);
  EXPECT_EQ(bytes.size(), 5u + 88u + sent.config.size());
  cosim::FrameReader reader;
  const cosim::Hello got = cosim::decode_hello(onlyFrame(reader, bytes));
  EXPECT_EQ(got.protocol_version, cosim::kProtocolVersion);
  EXPECT_EQ(got.mirror_faces, 6u);
  EXPECT_EQ(bits(got.mirror_speed_rad_s), bits(sent.mirror_speed_rad_s));
  EXPECT_EQ(bits(got.face_period_s), bits(sent.face_period_s));
  EXPECT_EQ(bits(got.scan_half_angle_rad), bits(sent.scan_half_angle_rad));
  EXPECT_EQ(got.mount_height_m, 0.4);
  EXPECT_EQ(got.reply_timeout_s, 5.0);
  EXPECT_EQ(got.config, sent.config);
}

TEST(Protocol, ScanCarriesEverySampleExactlyIncludingSpecialValues) {
  const double nan_with_payload = [] {
    const std::uint64_t b = 0x7ff8000000001234ull;
    double v;
    std::memcpy(&v, &b, sizeof v);
    return v;
  }();
  const std::vector<rg_sample> samples{
      {0.1, -0.45, 0.41, 1},
      {0.1 + 1e-17, -0.0, std::numeric_limits<double>::denorm_min(), 0},
      {std::numeric_limits<double>::infinity(), nan_with_payload, 0.0, -7},
  };
  const rg_scan scan{samples.data(), 3, 42, 12.345678901234567};
  Bytes bytes;
  cosim::append_scan(9, scan, &bytes);
  EXPECT_EQ(bytes.size(), 5u + 24u + 3u * cosim::kSampleBytes);
  cosim::FrameReader reader;
  cosim::Scan got;
  cosim::decode_scan(onlyFrame(reader, bytes), &got);
  EXPECT_EQ(got.sequence, 9u);
  EXPECT_EQ(got.face, 42u);
  EXPECT_EQ(bits(got.t_s), bits(scan.t_s));
  ASSERT_EQ(got.samples.size(), 3u);
  for (std::size_t i = 0; i < samples.size(); ++i) {
    EXPECT_EQ(bits(got.samples[i].t_s), bits(samples[i].t_s)) << i;
    EXPECT_EQ(bits(got.samples[i].angle_rad), bits(samples[i].angle_rad)) << i;
    EXPECT_EQ(bits(got.samples[i].range_m), bits(samples[i].range_m)) << i;
    EXPECT_EQ(got.samples[i].valid, samples[i].valid) << i;
  }
  const rg_scan view = got.view();
  EXPECT_EQ(view.count, 3u);
  EXPECT_EQ(view.face, 42u);
  EXPECT_EQ(view.samples, got.samples.data());
}

TEST(Protocol, AnEmptyScanIsAScan) {
  const rg_scan scan{nullptr, 0, 1, 0.5};
  Bytes bytes;
  cosim::append_scan(0, scan, &bytes);
  cosim::FrameReader reader;
  cosim::Scan got;
  got.samples.resize(5);
  cosim::decode_scan(onlyFrame(reader, bytes), &got);
  EXPECT_TRUE(got.samples.empty());
}

TEST(Protocol, CommandHasTheDocumentedByteLayout) {
  Bytes bytes;
  cosim::append_command({1, {1.5, -0.25, 1}}, &bytes);
  // docs/cosim-protocol.md: u32 length 29 | 'C' | u64 sequence | f64 | f64 | i32.
  // clang-format off
  const Bytes expected{0x1d, 0x00, 0x00, 0x00, 'C',
                       0x01, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,   // sequence 1
                       0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0xf8, 0x3f,   // 1.5 V
                       0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0xd0, 0xbf,   // -0.25 m
                       0x01, 0x00, 0x00, 0x00};                          // found
  // clang-format on
  EXPECT_EQ(bytes, expected);
  cosim::FrameReader reader;
  const cosim::Command got = cosim::decode_command(onlyFrame(reader, bytes));
  EXPECT_EQ(got.sequence, 1u);
  EXPECT_EQ(got.command.voltage_v, 1.5);
  EXPECT_EQ(got.command.target_y_m, -0.25);
  EXPECT_EQ(got.command.target_found, 1);
}

TEST(Protocol, WelcomeGoodbyeAndErrorRoundTrip) {
  Bytes bytes;
  cosim::append_welcome({cosim::kProtocolVersion, "a controller, v1 \xc3\xa9"}, &bytes);
  cosim::append_goodbye({123456789012ull}, &bytes);
  cosim::append_error({"it broke"}, &bytes);
  cosim::FrameReader reader;
  reader.feed(bytes.data(), bytes.size());
  cosim::FrameView frame;
  ASSERT_TRUE(reader.next(&frame));
  EXPECT_EQ(cosim::decode_welcome(frame).name, "a controller, v1 \xc3\xa9");
  ASSERT_TRUE(reader.next(&frame));
  EXPECT_EQ(cosim::decode_goodbye(frame).faces, 123456789012ull);
  ASSERT_TRUE(reader.next(&frame));
  EXPECT_EQ(cosim::decode_error(frame).text, "it broke");
  EXPECT_FALSE(reader.next(&frame));
  EXPECT_FALSE(reader.mid_frame());
}

TEST(Protocol, FramesSurviveAnySplitOfTheStream) {
  Bytes bytes;
  cosim::append_hello(sampleHello(), &bytes);
  cosim::append_command({7, {-3.0, 0.01, 0}}, &bytes);
  cosim::FrameReader reader;
  std::vector<cosim::MessageType> types;
  for (std::uint8_t byte : bytes) {
    reader.feed(&byte, 1);
    cosim::FrameView frame;
    while (reader.next(&frame)) {
      types.push_back(frame.type);
      if (frame.type == cosim::MessageType::kCommand) {
        EXPECT_EQ(cosim::decode_command(frame).sequence, 7u);
      } else {
        EXPECT_EQ(cosim::decode_hello(frame).config, sampleHello().config);
      }
    }
  }
  EXPECT_EQ(types, (std::vector<cosim::MessageType>{cosim::MessageType::kHello,
                                                    cosim::MessageType::kCommand}));
  EXPECT_FALSE(reader.mid_frame());
}

TEST(Protocol, APartialFrameWaitsAndIsReportedAsMidFrame) {
  Bytes bytes;
  cosim::append_goodbye({3}, &bytes);
  cosim::FrameReader reader;
  reader.feed(bytes.data(), bytes.size() - 1);
  cosim::FrameView frame;
  EXPECT_FALSE(reader.next(&frame));
  EXPECT_TRUE(reader.mid_frame());
}

TEST(Protocol, GarbageIsRefusedFromItsHeaderAlone) {
  const auto headerRefused = [](const Bytes& bytes, const std::string& needle) {
    cosim::FrameReader reader;
    reader.feed(bytes.data(), bytes.size());
    cosim::FrameView frame;
    try {
      reader.next(&frame);
      ADD_FAILURE() << "accepted a header; expected '" << needle << "'";
    } catch (const cosim::ProtocolError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  const std::string text = "hello world\n";
  headerRefused(Bytes(text.begin(), text.end()), "exceeds the limit");
  headerRefused(Bytes{0, 0, 0, 0, 'C'}, "length 0");
  headerRefused(Bytes{1, 0, 0, 0, 'Z'}, "unknown message type 0x5a");
  headerRefused(Bytes{0x01, 0x00, 0x00, 0x04, 'S'}, "exceeds the limit of 67108864");
}

TEST(Protocol, EveryMalformedMessageIsRefusedWithAReason) {
  Bytes hello;
  cosim::append_hello(sampleHello(), &hello);
  const auto decodeHello = [](const cosim::FrameView& f) { cosim::decode_hello(f); };
  const auto decodeWelcome = [](const cosim::FrameView& f) { cosim::decode_welcome(f); };
  const auto decodeCommand = [](const cosim::FrameView& f) { cosim::decode_command(f); };
  const auto decodeGoodbye = [](const cosim::FrameView& f) { cosim::decode_goodbye(f); };
  const auto decodeError = [](const cosim::FrameView& f) { cosim::decode_error(f); };
  const auto decodeScan = [](const cosim::FrameView& f) {
    cosim::Scan scan;
    cosim::decode_scan(f, &scan);
  };

  // Truncated and overlong payloads.
  Bytes truncated = payloadOf(hello);
  truncated.resize(40);
  expectRefused(rawFrame('H', truncated), decodeHello, "ends before its fields do");
  Bytes command;
  cosim::append_command({0, {0, 0, 0}}, &command);
  Bytes overlong = payloadOf(command);
  overlong.push_back(0);
  expectRefused(rawFrame('C', overlong), decodeCommand, "1 unexpected bytes after");
  Bytes short_command = payloadOf(command);
  short_command.resize(20);
  expectRefused(rawFrame('C', short_command), decodeCommand, "the payload of 20 bytes ends");
  expectRefused(rawFrame('G', Bytes(7, 0)), decodeGoodbye, "ends before its fields do");

  // Magic and version.
  Bytes bad_magic = payloadOf(hello);
  bad_magic[0] = 'X';
  expectRefused(rawFrame('H', bad_magic), decodeHello, "the magic is not 'RGCS'");
  Bytes version_2 = payloadOf(hello);
  version_2[4] = 2;
  expectRefused(rawFrame('H', version_2), decodeHello, "protocol version 2 is not supported");
  Bytes welcome;
  cosim::append_welcome({cosim::kProtocolVersion, "x"}, &welcome);
  Bytes welcome_v0 = payloadOf(welcome);
  welcome_v0[4] = 0;
  expectRefused(rawFrame('W', welcome_v0), decodeWelcome, "protocol version 0 is not supported");

  // Strings: a length beyond the payload, a NUL in the configuration.
  Bytes long_text{0xff, 0, 0, 0, 'a'};
  expectRefused(rawFrame('E', long_text), decodeError, "ends before its fields do");
  cosim::Hello with_nul = sampleHello();
  with_nul.config = std::string("mode=row\0x", 10);
  Bytes nul;
  cosim::append_hello(with_nul, &nul);
  expectRefused(nul, decodeHello, "NUL byte");
  // A WELCOME name that is not UTF-8 was accepted and failed the summary's
  // JSON at the end of the run: every protocol string is checked on arrival.
  for (const std::string& bad : {std::string("\xff"), std::string("a\xc3"),
                                 std::string("\xed\xa0\x80"), std::string("\xc0\xaf")}) {
    Bytes not_utf8;
    cosim::append_welcome({cosim::kProtocolVersion, bad}, &not_utf8);
    expectRefused(not_utf8, decodeWelcome, "is not UTF-8");
  }
  Bytes error_not_utf8;
  cosim::append_error({"bad \xfe"}, &error_not_utf8);
  expectRefused(error_not_utf8, decodeError, "is not UTF-8");

  // A scan whose sample count does not match its bytes.
  const std::vector<rg_sample> two(2, rg_sample{0, 0, 0.4, 1});
  Bytes scan;
  cosim::append_scan(0, rg_scan{two.data(), 2, 0, 0}, &scan);
  Bytes miscounted = payloadOf(scan);
  miscounted[20] = 3;
  expectRefused(rawFrame('S', miscounted), decodeScan, "3 samples announced (84 bytes) but 56");

  // A message of another type than expected.
  expectRefused(hello, decodeCommand, "expected a command message, got a hello message");
  expectRefused(command, decodeError, "expected an error message, got a command message");
}

}  // namespace
