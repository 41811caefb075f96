#include "fd_channel.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>

namespace rowguide::host {

bool FdChannel::read(cosim::FrameView* frame) {
  while (!reader_.next(frame)) {
    const ssize_t count = ::read(in_fd_, chunk_.data(), chunk_.size());
    if (count < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error(std::string("cannot read the simulator's messages: ") +
                               std::strerror(errno));
    }
    if (count == 0) {
      if (reader_.mid_frame()) {
        throw cosim::ProtocolError("the input ended in the middle of a message");
      }
      return false;
    }
    reader_.feed(chunk_.data(), static_cast<std::size_t>(count));
  }
  return true;
}

bool FdChannel::write(const std::vector<std::uint8_t>& bytes) {
  const std::uint8_t* data = bytes.data();
  std::size_t left = bytes.size();
  while (left > 0) {
    const ssize_t count = ::write(out_fd_, data, left);
    if (count < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    data += count;
    left -= static_cast<std::size_t>(count);
  }
  return true;
}

}  // namespace rowguide::host
