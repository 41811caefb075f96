#pragma once
// One thread beside the caller's that runs jobs in the order they were
// posted: the field's tiles made ahead of the machine, and the tiles it
// has left behind freed, while the step loop goes on.

#include <condition_variable>
#include <deque>
#include <future>
#include <mutex>
#include <thread>
#include <type_traits>
#include <utility>

namespace rowsim {

class BackgroundWorker {
 public:
  BackgroundWorker() = default;
  // Waits for the job in progress; jobs not yet started are dropped unrun
  // (what they hold is freed, their futures report a broken promise).
  ~BackgroundWorker();
  BackgroundWorker(const BackgroundWorker&) = delete;
  BackgroundWorker& operator=(const BackgroundWorker&) = delete;

  // Queues `job` (callable with no argument) and returns its future; the
  // job's exception, if any, is rethrown by the future's get(). The thread
  // starts with the first job, so a worker that is never posted to never
  // exists: a fork without exec (a mesh import's child) must come before
  // it, as a process that forks should have one thread.
  template <class Job>
  std::future<std::invoke_result_t<Job&>> post(Job job) {
    std::packaged_task<std::invoke_result_t<Job&>()> task(std::move(job));
    auto result = task.get_future();
    push(std::packaged_task<void()>(std::move(task)));
    return result;
  }

 private:
  void push(std::packaged_task<void()> job);
  void run();

  std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<std::packaged_task<void()>> jobs_;  // guarded by mutex_
  bool stopping_ = false;                        // guarded by mutex_
  std::thread thread_;                           // started by the first push
};

}  // namespace rowsim
