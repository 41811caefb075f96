#pragma once
// A run stepped from outside, one mirror face at a time: the loop a
// learning agent or an optimiser drives (reset, then a command per face).
// The simulation keeps its own order of work: it runs on a thread of its
// own and stops inside its controller's exchange, where it hands over the
// face's scan and waits for the command; the caller's thread and it never
// run at once, so the run is the same, bit for bit, as with a controller
// in the loop that answers the same commands.

#include <atomic>
#include <condition_variable>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "rowguide/rowguide.h"
#include "sim/run/simulation.hpp"
#include "sim/scenario/scenario.hpp"

namespace rowsim::python {

// One face's scan, owning its samples.
struct FaceScan {
  std::vector<rg_sample> samples;
  std::uint32_t face = 0;  // the mirror's running face number
  double t_s = 0;          // hand-over time [s]
  rg_scan view() const {
    return {samples.data(), static_cast<std::uint32_t>(samples.size()), face, t_s};
  }
};

class FaceStepper {
 public:
  // Called about every 20 ms of wall time while the caller waits for the
  // simulation; it may throw (a signal for the caller), which abandons the
  // run in progress.
  using WaitHook = std::function<void()>;

  FaceStepper(scenario::Scenario scenario, int threads);
  ~FaceStepper();  // abandons a run in progress
  FaceStepper(const FaceStepper&) = delete;
  FaceStepper& operator=(const FaceStepper&) = delete;

  // Starts the run afresh; the first face's scan, or null when the run
  // ended without one.
  const FaceScan* reset(const WaitHook& hook);
  // Answers the face last returned and runs to the next one's end; null
  // when the run has ended. Throws std::logic_error before reset() or once
  // the run has ended.
  const FaceScan* step(const rg_command& command, const WaitHook& hook);
  bool started() const { return sim_ != nullptr; }
  bool done() const { return phase_ == Phase::kEnded; }
  // The run (stopped at a face's hand-over, or ended), for its state and
  // metrics; null before reset().
  const run::Simulation* simulation() const { return sim_.get(); }

 private:
  enum class Phase { kIdle, kRunning, kScanReady, kEnded };
  class HandoffLink;
  struct Abandoned {};  // unwinds the simulation's thread when the run is abandoned

  void work();
  // Waits while the simulation runs; rethrows what ended it.
  const FaceScan* waitForFace(std::unique_lock<std::mutex>& lock, const WaitHook& hook);
  void abandon();

  scenario::Scenario scenario_;
  int threads_;
  std::unique_ptr<run::Simulation> sim_;
  std::thread worker_;
  std::mutex mutex_;
  std::condition_variable changed_;
  Phase phase_ = Phase::kIdle;
  std::atomic<bool> abandoned_{false};  // set by abandon(), read by the simulation's thread
  FaceScan scan_;
  rg_command command_{};
  std::exception_ptr failure_;
};

}  // namespace rowsim::python
