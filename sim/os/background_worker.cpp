#include "sim/os/background_worker.hpp"

namespace rowsim {

BackgroundWorker::~BackgroundWorker() {
  std::deque<std::packaged_task<void()>> unrun;
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
    unrun.swap(jobs_);
  }
  wake_.notify_one();
  if (thread_.joinable()) thread_.join();
}

void BackgroundWorker::push(std::packaged_task<void()> job) {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    jobs_.push_back(std::move(job));
    if (!thread_.joinable()) thread_ = std::thread([this] { run(); });
  }
  wake_.notify_one();
}

void BackgroundWorker::run() {
  for (;;) {
    std::packaged_task<void()> job;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [this] { return stopping_ || !jobs_.empty(); });
      if (stopping_) return;
      job = std::move(jobs_.front());
      jobs_.pop_front();
    }
    job();  // a packaged task keeps its job's exception for the future
  }
}

}  // namespace rowsim
