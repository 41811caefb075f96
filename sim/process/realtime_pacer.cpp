#include "sim/process/realtime_pacer.hpp"

#include "sim/os/interruptible_wait.hpp"

namespace rowsim {

void RealtimePacer::waitUntil(double t_s) {
  using Clock = std::chrono::steady_clock;
  const auto simulated =
      std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(t_s));
  if (!origin_) origin_ = Clock::now() - simulated;
  sleepUntil(*origin_ + simulated);
}

}  // namespace rowsim
