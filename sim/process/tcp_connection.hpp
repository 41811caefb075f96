#pragma once
// A TCP client connection (IPv4 or IPv6) as a ByteStream: for a controller
// that already runs elsewhere, e.g. on the implement's computer. Nagle's
// algorithm is off: every message is small and waited for.

#include <cstdint>
#include <string>

#include "sim/process/byte_stream.hpp"

namespace rowsim {

struct HostPort {
  std::string host;  // a name or a numeric address, without IPv6 brackets
  std::uint16_t port = 0;
};

// "HOST:PORT" or "[IPV6]:PORT". Throws std::invalid_argument.
HostPort parseHostPort(const std::string& text);

class TcpConnection : public ByteStream {
 public:
  // Connects before the deadline, trying again 100 ms after every failed
  // attempt (a controller still starting up refuses; a network still coming
  // up is unreachable). Throws std::runtime_error naming the address and the
  // last attempt's reason.
  TcpConnection(const HostPort& address, Deadline deadline);
  ~TcpConnection() override;
  TcpConnection(const TcpConnection&) = delete;
  TcpConnection& operator=(const TcpConnection&) = delete;

  StreamStatus writeAll(const std::uint8_t* data, std::size_t size, Deadline deadline) override;
  ReadResult readSome(std::uint8_t* buffer, std::size_t capacity, Deadline deadline) override;
  std::string describeEnd() override { return "the peer closed the connection"; }
  // Closes the connection; the peer sees its end at once.
  void close(std::chrono::milliseconds grace) override;

 private:
  int fd_ = -1;
};

}  // namespace rowsim
