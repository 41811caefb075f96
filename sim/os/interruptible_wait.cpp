#include "sim/os/interruptible_wait.hpp"

#include <poll.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>
#include <thread>

#include "sim/os/interrupt.hpp"

namespace rowsim {
namespace {

using Clock = std::chrono::steady_clock;

// Milliseconds of the next slice: the time left, rounded up, at most kWaitSlice.
int sliceMs(Deadline deadline) {
  const auto left = std::chrono::ceil<std::chrono::milliseconds>(deadline - Clock::now());
  return static_cast<int>(
      std::clamp<std::chrono::milliseconds::rep>(left.count(), 0, kWaitSlice.count()));
}

}  // namespace

bool waitForFd(int fd, short events, Deadline deadline) {
  for (;;) {
    throwIfInterrupted();
    if (Clock::now() >= deadline) return false;
    pollfd p{fd, events, 0};
    const int ready = ::poll(&p, 1, sliceMs(deadline));
    if (ready > 0) return true;
    if (ready < 0 && errno != EINTR) {
      throw std::runtime_error(std::string("poll failed: ") + std::strerror(errno));
    }
  }
}

void sleepUntil(Deadline deadline) {
  for (;;) {
    throwIfInterrupted();
    const Deadline now = Clock::now();
    if (now >= deadline) return;
    std::this_thread::sleep_until(std::min(deadline, now + kWaitSlice));
  }
}

}  // namespace rowsim
