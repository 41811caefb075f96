// Frames in and out over a pair of file descriptors, blocking: rowguide-host
// serves one simulator and has nothing else to do while it waits.
#ifndef ROWGUIDE_HOST_FD_CHANNEL_H
#define ROWGUIDE_HOST_FD_CHANNEL_H

#include <cstdint>
#include <vector>

#include "rowguide/cosim_protocol.h"

namespace rowguide::host {

class FdChannel {
 public:
  FdChannel(int in_fd, int out_fd) : in_fd_(in_fd), out_fd_(out_fd) {}

  // The next frame; false at end of input between frames. Throws
  // cosim::ProtocolError for a malformed frame or an end of input inside
  // one, std::runtime_error for a failed read.
  bool read(cosim::FrameView* frame);
  // Writes every byte; false when the peer is gone.
  bool write(const std::vector<std::uint8_t>& bytes);

 private:
  int in_fd_;
  int out_fd_;
  cosim::FrameReader reader_;
  std::vector<std::uint8_t> chunk_ = std::vector<std::uint8_t>(64 * 1024);
};

}  // namespace rowguide::host

#endif  // ROWGUIDE_HOST_FD_CHANNEL_H
