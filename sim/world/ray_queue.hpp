#pragma once
// The laser's rays, asked in order and answered in order: cast at once, or
// on a thread of their own while the caller's thread goes on stepping the
// machine (a ray's answer is needed only when its face is handed to the
// controller, tens of physics steps later).
//
// On the thread, rays are handed over in small batches (waking a sleeping
// thread costs more than a ray), and the caller waits only for an answer it
// needs now; the rays it has not handed over yet it then casts itself. The
// answers are those of the casts made one by one, in order: whoever changes
// what the rays can hit settles the queue first.

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

#include "sim/core/ray_answer.hpp"
#include "sim/world/ray_query.hpp"

namespace rowsim::world {

class RayQueue {
 public:
  // `cast` answers one ray: on the caller's thread as each ray is asked,
  // until castOnOwnThread().
  explicit RayQueue(std::function<RayAnswer(const RayQuery&)> cast);
  ~RayQueue();  // waits for the batch being cast, drops the rest
  RayQueue(const RayQueue&) = delete;
  RayQueue& operator=(const RayQueue&) = delete;

  // From now on `cast` runs on a thread of the queue's own, alone there:
  // what it reads must not change while rays are in flight (settle()
  // first). Before the first ray is asked.
  void castOnOwnThread();

  // Queues a ray and returns its number, counting from 0 in the order asked.
  // The thread starts with the first batch handed over (rowsim forks while
  // a run is set up, and a process that forks should have one thread).
  std::int64_t ask(const RayQuery& ray);
  // The answer to ray n (asked, and not older than the last answered before
  // it: answers are read in order), waiting for it if it is not in yet.
  RayAnswer answer(std::int64_t n);
  // Returns once every ray asked so far is answered.
  void settle();
  // Hands the rays asked so far to the thread now, short of a batch (a
  // face's last rays, which the next face's would take long to fill).
  void flush();

 private:
  void handOver();
  // Takes answers until `count` rays in all are answered.
  void collect(std::int64_t count);
  // Waits until the thread has answered `count` rays in all (at most those
  // handed over) and takes its answers.
  void takeAnswered(std::int64_t count);
  void run();

  std::function<RayAnswer(const RayQuery&)> cast_;
  bool own_thread_ = false;
  // The caller's side alone.
  std::vector<RayQuery> outbox_;   // asked, not yet handed over
  std::deque<RayAnswer> answers_;  // answers taken, from ray number first_answer_ on
  std::int64_t first_answer_ = 0;  // the number of answers_.front()
  std::int64_t asked_ = 0;         // rays asked in all
  std::int64_t handed_ = 0;        // rays handed over to the thread in all
  std::int64_t taken_ = 0;         // of those, answers taken
  // Shared, guarded by mutex_.
  std::mutex mutex_;
  std::condition_variable work_ready_;  // the thread sleeps on it for rays
  std::condition_variable answers_in_;  // the caller sleeps on it for answers
  std::vector<RayQuery> inbox_;         // handed over, not yet taken by the thread
  std::vector<RayAnswer> answered_;     // answered, not yet taken by the caller
  std::int64_t answered_count_ = 0;     // rays the thread answered in all
  bool thread_asleep_ = false;
  bool caller_asleep_ = false;
  bool stopping_ = false;
  std::thread thread_;
};

}  // namespace rowsim::world
