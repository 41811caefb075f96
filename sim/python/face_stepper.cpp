#include "sim/python/face_stepper.hpp"

#include <chrono>
#include <stdexcept>

#include "sim/controller_link/controller_factory.hpp"

namespace rowsim::python {

// The controller side of the hand-over: a face's scan out to the caller,
// its command back.
class FaceStepper::HandoffLink final : public controller_link::ControllerLink {
 public:
  HandoffLink(controller_link::LinkSettings settings, FaceStepper& stepper)
      : ControllerLink(std::move(settings)), stepper_(stepper) {}

 protected:
  rg_command exchange(const rg_scan& scan, std::uint64_t) override {
    std::unique_lock<std::mutex> lock(stepper_.mutex_);
    stepper_.scan_.samples.assign(scan.samples, scan.samples + scan.count);
    stepper_.scan_.face = scan.face;
    stepper_.scan_.t_s = scan.t_s;
    stepper_.phase_ = Phase::kScanReady;
    stepper_.changed_.notify_all();
    stepper_.changed_.wait(
        lock, [this] { return stepper_.abandoned_ || stepper_.phase_ == Phase::kRunning; });
    if (stepper_.abandoned_) throw Abandoned{};
    return stepper_.command_;
  }
  void goodbye(std::uint64_t) override {}
  nlohmann::json identity() const override { return {{"transport", "stepped"}}; }

 private:
  FaceStepper& stepper_;
};

FaceStepper::FaceStepper(scenario::Scenario scenario, int threads)
    : scenario_(std::move(scenario)), threads_(threads) {}

FaceStepper::~FaceStepper() { abandon(); }

void FaceStepper::abandon() {
  if (worker_.joinable()) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      abandoned_ = true;
    }
    changed_.notify_all();
    worker_.join();
  }
  sim_.reset();
  abandoned_ = false;
  failure_ = nullptr;
  phase_ = Phase::kIdle;
}

void FaceStepper::work() {
  try {
    while (!sim_->finished()) {
      sim_->step();
      if (abandoned_) return;
    }
  } catch (const Abandoned&) {
  } catch (...) {
    std::lock_guard<std::mutex> lock(mutex_);
    failure_ = std::current_exception();
  }
  std::lock_guard<std::mutex> lock(mutex_);
  phase_ = Phase::kEnded;
  changed_.notify_all();
}

const FaceScan* FaceStepper::waitForFace(std::unique_lock<std::mutex>& lock, const WaitHook& hook) {
  while (phase_ == Phase::kRunning) {
    if (changed_.wait_for(lock, std::chrono::milliseconds(20),
                          [this] { return phase_ != Phase::kRunning; })) {
      break;
    }
    if (hook) {
      lock.unlock();
      try {
        hook();
      } catch (...) {
        abandon();
        throw;
      }
      lock.lock();
    }
  }
  if (phase_ == Phase::kEnded) {
    if (failure_) {
      const std::exception_ptr failure = failure_;
      lock.unlock();
      abandon();
      std::rethrow_exception(failure);
    }
    return nullptr;
  }
  return &scan_;
}

const FaceScan* FaceStepper::reset(const WaitHook& hook) {
  abandon();
  // Built on the caller's thread: a scenario that cannot be built (a missing
  // mesh, a controller key out of range) is an error of reset() itself.
  sim_ = std::make_unique<run::Simulation>(scenario_, threads_, [this](const std::string&) {
    return std::make_unique<HandoffLink>(controller_link::linkSettings(scenario_), *this);
  });
  std::unique_lock<std::mutex> lock(mutex_);
  phase_ = Phase::kRunning;
  worker_ = std::thread([this] { work(); });
  return waitForFace(lock, hook);
}

const FaceScan* FaceStepper::step(const rg_command& command, const WaitHook& hook) {
  std::unique_lock<std::mutex> lock(mutex_);
  if (phase_ == Phase::kIdle) throw std::logic_error("step_face() before reset()");
  if (phase_ == Phase::kEnded) throw std::logic_error("step_face() after the run has ended");
  command_ = command;
  phase_ = Phase::kRunning;
  changed_.notify_all();
  return waitForFace(lock, hook);
}

}  // namespace rowsim::python
