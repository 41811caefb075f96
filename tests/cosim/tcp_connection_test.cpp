// TcpConnection: HOST:PORT parsing, a round trip with a listener on the
// loopback address, a refused connection retried until its deadline, and a
// peer that closes. Nothing listens anywhere but 127.0.0.1.

#include "sim/process/tcp_connection.hpp"

#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <stdexcept>
#include <thread>

#include "tests/support/deadline.hpp"

namespace rowsim {
namespace {

using Clock = std::chrono::steady_clock;

using test::in;

// A socket listening on 127.0.0.1 at a free port.
struct Listener {
  Listener() {
    fd = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    ::bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof address);
    ::listen(fd, 1);
    socklen_t length = sizeof address;
    ::getsockname(fd, reinterpret_cast<sockaddr*>(&address), &length);
    port = ntohs(address.sin_port);
  }
  ~Listener() { ::close(fd); }
  int fd = -1;
  std::uint16_t port = 0;
};

TEST(TcpConnection, ParsesHostAndPort) {
  EXPECT_EQ(parseHostPort("127.0.0.1:5555").host, "127.0.0.1");
  EXPECT_EQ(parseHostPort("127.0.0.1:5555").port, 5555);
  EXPECT_EQ(parseHostPort("localhost:1").host, "localhost");
  EXPECT_EQ(parseHostPort("[::1]:65535").host, "::1");
  EXPECT_EQ(parseHostPort("[::1]:65535").port, 65535);
  for (const char* bad :
       {"127.0.0.1", ":5555", "host:", "host:0", "host:65536", "host:55x", "[::1]5"}) {
    EXPECT_THROW(parseHostPort(bad), std::invalid_argument) << bad;
  }
}

TEST(TcpConnection, BytesGoBothWaysWithAListenerOnLoopback) {
  Listener listener;
  std::thread echo([&] {
    const int peer = ::accept(listener.fd, nullptr, nullptr);
    char buffer[64];
    const ssize_t n = ::recv(peer, buffer, sizeof buffer, 0);
    ::send(peer, buffer, static_cast<std::size_t>(n), 0);
    ::close(peer);
  });
  TcpConnection connection({"127.0.0.1", listener.port}, in(5));
  const std::uint8_t message[] = {'R', 'G', 0, 'C', 'S'};
  ASSERT_EQ(connection.writeAll(message, sizeof message, in(5)), StreamStatus::kOk);
  std::uint8_t back[sizeof message] = {};
  std::size_t got = 0;
  while (got < sizeof message) {
    const ReadResult r = connection.readSome(back + got, sizeof back - got, in(5));
    ASSERT_EQ(r.status, StreamStatus::kOk);
    got += r.bytes;
  }
  EXPECT_EQ(std::string(back, back + got), std::string(message, message + sizeof message));
  echo.join();
  std::uint8_t byte;
  EXPECT_EQ(connection.readSome(&byte, 1, in(5)).status, StreamStatus::kClosed);
  EXPECT_EQ(connection.describeEnd(), "the peer closed the connection");
}

TEST(TcpConnection, ARefusedConnectionIsRetriedUntilTheDeadline) {
  std::uint16_t port = 0;
  {
    Listener closed;  // a port that was free a moment ago, nobody listening now
    port = closed.port;
  }
  const auto started = Clock::now();
  try {
    TcpConnection connection({"127.0.0.1", port}, in(0.4));
    ADD_FAILURE() << "connected";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()),
              "cannot connect to 127.0.0.1:" + std::to_string(port) + ": Connection refused");
  }
  const double took_s = std::chrono::duration<double>(Clock::now() - started).count();
  EXPECT_GE(took_s, 0.35);
  EXPECT_LT(took_s, 1.5);
}

TEST(TcpConnection, AListenerThatAppearsLateIsReached) {
  std::uint16_t port = 0;
  {
    Listener probe;
    port = probe.port;
  }
  std::thread late([port] {
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
    const int one = 1;
    ::setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    address.sin_port = htons(port);
    if (::bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof address) == 0 &&
        ::listen(fd, 1) == 0) {
      ::close(::accept(fd, nullptr, nullptr));
    }
    ::close(fd);
  });
  EXPECT_NO_THROW(TcpConnection({"127.0.0.1", port}, in(5)));
  late.join();
}

}  // namespace
}  // namespace rowsim
