#include "sim/world/ray_queue.hpp"

#include <algorithm>
#include <stdexcept>
#include <utility>

namespace rowsim::world {
namespace {
// Rays handed over at once. Waking the sleeping thread costs the caller a
// system call and the thread some 50-100 us on a virtual machine, so it is
// woken once a batch; 4 and 16 were slower in rowsim bench than 8
// (docs/performance.md).
constexpr std::size_t kBatch = 8;
}  // namespace

RayQueue::RayQueue(std::function<RayAnswer(const RayQuery&)> cast) : cast_(std::move(cast)) {}

void RayQueue::castOnOwnThread() {
  if (asked_ > 0) throw std::logic_error("RayQueue::castOnOwnThread after rays were asked");
  own_thread_ = true;
  outbox_.reserve(kBatch);
}

RayQueue::~RayQueue() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  work_ready_.notify_one();
  if (thread_.joinable()) thread_.join();
}

std::int64_t RayQueue::ask(const RayQuery& ray) {
  if (!own_thread_) {
    answers_.push_back(cast_(ray));
    return asked_++;
  }
  outbox_.push_back(ray);
  if (outbox_.size() >= kBatch) handOver();
  return asked_++;
}

void RayQueue::flush() {
  if (own_thread_ && !outbox_.empty()) handOver();
}

void RayQueue::handOver() {
  bool wake = false;
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (!thread_.joinable()) thread_ = std::thread([this] { run(); });
    inbox_.insert(inbox_.end(), outbox_.begin(), outbox_.end());
    wake = thread_asleep_;
  }
  handed_ += static_cast<std::int64_t>(outbox_.size());
  outbox_.clear();
  if (wake) work_ready_.notify_one();
}

void RayQueue::takeAnswered(std::int64_t count) {
  if (taken_ >= count) return;
  std::unique_lock<std::mutex> lock(mutex_);
  caller_asleep_ = true;
  answers_in_.wait(lock, [&] { return answered_count_ >= count; });
  caller_asleep_ = false;
  answers_.insert(answers_.end(), answered_.begin(), answered_.end());
  taken_ += static_cast<std::int64_t>(answered_.size());
  answered_.clear();
}

void RayQueue::collect(std::int64_t count) {
  if (first_answer_ + static_cast<std::int64_t>(answers_.size()) >= count) return;
  takeAnswered(std::min(count, handed_));
  if (count <= handed_) return;
  // Every ray handed over is answered: the thread is idle and takes
  // nothing until the next hand-over, so the rest are cast here rather
  // than woken for.
  for (const RayQuery& ray : outbox_) answers_.push_back(cast_(ray));
  outbox_.clear();
}

RayAnswer RayQueue::answer(std::int64_t n) {
  collect(n + 1);
  // Answers are read in order: those before n are not needed again.
  while (first_answer_ < n) {
    answers_.pop_front();
    ++first_answer_;
  }
  return answers_.front();
}

void RayQueue::settle() { collect(asked_); }

void RayQueue::run() {
  std::vector<RayQuery> batch;
  std::vector<RayAnswer> answers;
  for (;;) {
    {
      std::unique_lock<std::mutex> lock(mutex_);
      thread_asleep_ = true;
      work_ready_.wait(lock, [this] { return stopping_ || !inbox_.empty(); });
      thread_asleep_ = false;
      if (stopping_) return;
      batch.swap(inbox_);
    }
    answers.clear();
    for (const RayQuery& ray : batch) answers.push_back(cast_(ray));
    batch.clear();
    bool wake = false;
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      answered_.insert(answered_.end(), answers.begin(), answers.end());
      answered_count_ += static_cast<std::int64_t>(answers.size());
      wake = caller_asleep_;
    }
    if (wake) answers_in_.notify_one();
  }
}

}  // namespace rowsim::world
