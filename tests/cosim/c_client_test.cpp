// rowguide-c-client, the plain-C client written from docs/cosim-protocol.md:
// what it does with a malformed simulator (found by fuzz_c_client). It
// answers ERROR and exits with status 1, reads nothing a count does not
// prove is in the frame, and frees what it took on every path (checked by
// LeakSanitizer in the sanitizer pass).

#include <gtest/gtest.h>

#include <chrono>
#include <cstdint>
#include <vector>

#include "tests/cosim/protocol_peer.hpp"

namespace rowsim {
namespace {

constexpr std::size_t kConfigCountOffset = 5 + 84;  // frame header, then the HELLO's fields

void expectRefusedWithStatus1(Peer& client, const std::string& error) {
  EXPECT_EQ(client.receiveError(), error);
  client.child().close(std::chrono::milliseconds(5000));
  ASSERT_TRUE(client.child().poll());
  EXPECT_EQ(client.child().poll()->describe(), "exited with status 1");
}

// Its config's byte count said 2.5 GB in a 188-byte frame, and the client
// allocated that much before it compared the count with the frame.
TEST(RowguideCClient, AHelloWhoseConfigCountExceedsItsFrameIsRefused) {
  Peer client({ROWGUIDE_C_CLIENT}, "[rowguide-c-client] ");
  std::vector<std::uint8_t> hello = helloFor("mode=groove");
  for (int i = 0; i < 4; ++i) hello[kConfigCountOffset + i] = 0x97;
  client.send(hello);
  expectRefusedWithStatus1(client, "malformed hello message");
}

// A NUL would have cut the configuration short without a word.
TEST(RowguideCClient, AConfigWithANulByteIsRefused) {
  Peer client({ROWGUIDE_C_CLIENT}, "[rowguide-c-client] ");
  client.send(helloFor(std::string("mode=groove\0;x=1", 16)));
  expectRefusedWithStatus1(client, "malformed hello message");
}

// An ERROR during the scans ended the client with status 0.
TEST(RowguideCClient, AnErrorDuringTheScansEndsItWithStatus1) {
  Peer client({ROWGUIDE_C_CLIENT}, "[rowguide-c-client] ");
  client.send(helloFor("mode=groove"));
  ASSERT_EQ(client.receive().type, cosim::MessageType::kWelcome);
  client.send({5, 0, 0, 0, 'S', 1, 2, 3, 4});  // a scan of 4 bytes, not 24 and more
  expectRefusedWithStatus1(client, "expected a scan or goodbye message");
}

}  // namespace
}  // namespace rowsim
