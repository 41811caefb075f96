#include "sim/process/tcp_connection.hpp"

#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "sim/os/interruptible_wait.hpp"

namespace rowsim {
namespace {

using Clock = std::chrono::steady_clock;

// One non-blocking connect attempt to one address: the socket, or -1 with
// errno set.
int connectOnce(const addrinfo& address, Deadline deadline) {
  const int fd = ::socket(address.ai_family, address.ai_socktype | SOCK_NONBLOCK | SOCK_CLOEXEC,
                          address.ai_protocol);
  if (fd < 0) return -1;
  int error = 0;
  if (::connect(fd, address.ai_addr, address.ai_addrlen) != 0) {
    error = errno;
    if (error == EINPROGRESS || error == EINTR) {
      if (!waitForFd(fd, POLLOUT, deadline)) {
        error = ETIMEDOUT;
      } else {
        socklen_t length = sizeof error;
        ::getsockopt(fd, SOL_SOCKET, SO_ERROR, &error, &length);
      }
    }
  }
  if (error != 0) {
    ::close(fd);
    errno = error;
    return -1;
  }
  const int one = 1;
  ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
  return fd;
}

}  // namespace

HostPort parseHostPort(const std::string& text) {
  HostPort address;
  std::string port;
  if (!text.empty() && text[0] == '[') {
    const auto close = text.find("]:");
    if (close == std::string::npos) {
      throw std::invalid_argument("'" + text + "': expected [IPV6]:PORT");
    }
    address.host = text.substr(1, close - 1);
    port = text.substr(close + 2);
  } else {
    const auto colon = text.rfind(':');
    if (colon == std::string::npos || colon == 0) {
      throw std::invalid_argument("'" + text + "': expected HOST:PORT, e.g. 127.0.0.1:5555");
    }
    address.host = text.substr(0, colon);
    port = text.substr(colon + 1);
  }
  const bool digits =
      !port.empty() && port.size() <= 5 &&
      std::all_of(port.begin(), port.end(), [](char c) { return c >= '0' && c <= '9'; });
  const long number = digits ? std::stol(port) : 0;
  if (address.host.empty() || number < 1 || number > 65535) {
    throw std::invalid_argument("'" + text + "': expected HOST:PORT with a port in 1..65535");
  }
  address.port = static_cast<std::uint16_t>(number);
  return address;
}

TcpConnection::TcpConnection(const HostPort& address, Deadline deadline) {
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* found = nullptr;
  const std::string service = std::to_string(address.port);
  const std::string where = address.host + ":" + service;
  if (const int error = ::getaddrinfo(address.host.c_str(), service.c_str(), &hints, &found)) {
    throw std::runtime_error("cannot resolve " + where + ": " + gai_strerror(error));
  }
  std::string reason = "no address";
  for (;;) {
    for (const addrinfo* a = found; a != nullptr && fd_ < 0; a = a->ai_next) {
      fd_ = connectOnce(*a, deadline);
      if (fd_ < 0) reason = std::strerror(errno);
    }
    if (fd_ >= 0) break;
    // Refused, unreachable or timed out: the controller (or its network) may
    // still be starting; try again shortly.
    sleepUntil(std::min(deadline, Clock::now() + kWaitSlice));
    if (Clock::now() >= deadline) break;
  }
  ::freeaddrinfo(found);
  if (fd_ < 0) throw std::runtime_error("cannot connect to " + where + ": " + reason);
}

TcpConnection::~TcpConnection() { close(std::chrono::milliseconds(0)); }

void TcpConnection::close(std::chrono::milliseconds) {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

StreamStatus TcpConnection::writeAll(const std::uint8_t* data, std::size_t size,
                                     Deadline deadline) {
  while (size > 0) {
    // MSG_NOSIGNAL: a peer that went away is EPIPE here, not SIGPIPE.
    const ssize_t sent = ::send(fd_, data, size, MSG_NOSIGNAL);
    if (sent > 0) {
      data += sent;
      size -= static_cast<std::size_t>(sent);
      continue;
    }
    if (errno == EINTR) continue;
    if (errno == EPIPE || errno == ECONNRESET) return StreamStatus::kClosed;
    if (errno != EAGAIN) {
      throw std::runtime_error(std::string("cannot send to the controller: ") +
                               std::strerror(errno));
    }
    if (!waitForFd(fd_, POLLOUT, deadline)) return StreamStatus::kTimedOut;
  }
  return StreamStatus::kOk;
}

ReadResult TcpConnection::readSome(std::uint8_t* buffer, std::size_t capacity, Deadline deadline) {
  for (;;) {
    const ssize_t count = ::recv(fd_, buffer, capacity, 0);
    if (count > 0) return {StreamStatus::kOk, static_cast<std::size_t>(count)};
    if (count == 0) return {StreamStatus::kClosed, 0};
    if (errno == EINTR) continue;
    if (errno == ECONNRESET) return {StreamStatus::kClosed, 0};
    if (errno != EAGAIN) {
      throw std::runtime_error(std::string("cannot receive from the controller: ") +
                               std::strerror(errno));
    }
    if (!waitForFd(fd_, POLLIN, deadline)) return {StreamStatus::kTimedOut, 0};
  }
}

}  // namespace rowsim
