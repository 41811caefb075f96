// rowguide-host speaks the protocol on stdin/stdout and computes exactly
// what the library computes in-process; what it cannot do (an unusable
// library, a refused configuration, a malformed message) it says in an
// ERROR message before it exits.

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "rowguide/cosim_protocol.h"
#include "rowguide/rowguide.h"
#include "sim/process/child_process.hpp"
#include "tests/cosim/protocol_peer.hpp"

namespace cosim = rowguide::cosim;

namespace rowsim {
namespace {

// A face over flat soil 0.4 m below the mirror with a 60 mm deep V-groove
// at `groove_y_m`, 100 samples over +-26 deg, a few of them dropouts.
std::vector<rg_sample> grooveFace(double groove_y_m, double t_s) {
  std::vector<rg_sample> samples;
  const double kPi = 3.14159265358979323846;
  for (int i = 0; i < 100; ++i) {
    const double alpha = (-26.0 + 52.0 * i / 99.0) * kPi / 180.0;
    double range_m = 0.4 / std::cos(alpha);
    const double y_m = range_m * std::sin(alpha);
    const double depth_m = std::max(0.0, 0.06 - 2.0 * std::abs(y_m - groove_y_m));
    range_m += depth_m / std::cos(alpha);
    samples.push_back({t_s + 1e-4 * i, alpha, range_m, i % 17 == 5 ? 0 : 1});
  }
  return samples;
}

const std::string kGrooveConfig = "mode=groove;mount_height_m=0.4;deadband_mm=10;moving_average=3";

TEST(RowguideHost, TheBuiltInRowguideGivesExactlyTheInProcessCommands) {
  Peer host({ROWGUIDE_HOST});
  host.send(helloFor(kGrooveConfig));
  const cosim::FrameView welcome = host.receive();
  ASSERT_EQ(welcome.type, cosim::MessageType::kWelcome);
  EXPECT_EQ(cosim::decode_welcome(welcome).name, "rowguide-host 1.0.0: built-in rowguide");

  char error[256];
  const std::unique_ptr<rg_controller, void (*)(rg_controller*)> reference(
      rg_create(kGrooveConfig.c_str(), error, sizeof error), rg_destroy);
  ASSERT_TRUE(reference) << error;
  const int faces = 30;
  for (int face = 0; face < faces; ++face) {
    const std::vector<rg_sample> samples = grooveFace(0.004 * face - 0.05, 0.0714 * face);
    const rg_scan scan{samples.data(), static_cast<std::uint32_t>(samples.size()),
                       static_cast<std::uint32_t>(face), 0.0714 * (face + 1)};
    rg_command expected{};
    ASSERT_EQ(rg_step(reference.get(), &scan, &expected), RG_OK);
    std::vector<std::uint8_t> bytes;
    cosim::append_scan(static_cast<std::uint64_t>(face), scan, &bytes);
    host.send(bytes);
    const cosim::Command got = cosim::decode_command(host.receive());
    EXPECT_EQ(got.sequence, static_cast<std::uint64_t>(face));
    EXPECT_EQ(std::memcmp(&got.command.voltage_v, &expected.voltage_v, sizeof(double)), 0) << face;
    EXPECT_EQ(std::memcmp(&got.command.target_y_m, &expected.target_y_m, sizeof(double)), 0)
        << face;
    EXPECT_EQ(got.command.target_found, expected.target_found) << face;
  }
  std::vector<std::uint8_t> bytes;
  cosim::append_goodbye({faces}, &bytes);
  host.send(bytes);
  EXPECT_EQ(cosim::decode_goodbye(host.receive()).faces, static_cast<std::uint64_t>(faces));
  host.child().close(std::chrono::milliseconds(5000));
  ASSERT_TRUE(host.child().poll());
  EXPECT_EQ(host.child().poll()->describe(), "exited with status 0");
}

TEST(RowguideHost, ARefusedConfigurationIsAnErrorMessage) {
  Peer host({ROWGUIDE_HOST});
  host.send(helloFor("mode=row;bogus=1"));
  const std::string error = host.receiveError();
  EXPECT_NE(error.find("the controller refused its configuration 'mode=row;bogus=1': unknown key "
                       "'bogus'"),
            std::string::npos)
      << error;
}

TEST(RowguideHost, AnUnusableLibraryIsAnErrorMessage) {
  Peer missing({ROWGUIDE_HOST, "/nonexistent/libcontroller.so"});
  missing.send(helloFor(""));
  EXPECT_NE(missing.receiveError().find(
                "cannot load the controller plugin /nonexistent/libcontroller.so"),
            std::string::npos);
  Peer not_a_plugin({ROWGUIDE_HOST, COSIM_NOT_A_PLUGIN});
  not_a_plugin.send(helloFor(""));
  EXPECT_NE(not_a_plugin.receiveError().find("lacks the rowguide.h symbol 'rg_abi_version'"),
            std::string::npos);
}

TEST(RowguideHost, MalformedAndOutOfOrderMessagesAreErrorMessages) {
  {
    Peer host({ROWGUIDE_HOST});
    const std::string garbage = "GET / HTTP/1.0\r\n\r\n";
    host.send(std::vector<std::uint8_t>(garbage.begin(), garbage.end()));
    EXPECT_NE(host.receiveError().find("exceeds the limit"), std::string::npos);
  }
  {
    Peer host({ROWGUIDE_HOST});
    std::vector<std::uint8_t> bytes;
    cosim::append_goodbye({0}, &bytes);
    host.send(bytes);
    EXPECT_EQ(host.receiveError(), "expected a hello message, got a goodbye message");
  }
  {
    Peer host({ROWGUIDE_HOST});
    host.send(helloFor(""));
    ASSERT_EQ(host.receive().type, cosim::MessageType::kWelcome);
    host.send(helloFor(""));
    EXPECT_EQ(host.receiveError(), "expected a scan message, got a hello message");
    host.child().close(std::chrono::milliseconds(5000));
    EXPECT_EQ(host.child().poll()->describe(), "exited with status 1");
  }
}

TEST(RowguideHost, TheEndOfItsInputEndsItQuietly) {
  Peer host({ROWGUIDE_HOST});
  host.send(helloFor(""));
  ASSERT_EQ(host.receive().type, cosim::MessageType::kWelcome);
  host.child().close(std::chrono::milliseconds(5000));
  ASSERT_TRUE(host.child().poll());
  EXPECT_EQ(host.child().poll()->describe(), "exited with status 0");
}

}  // namespace
}  // namespace rowsim
