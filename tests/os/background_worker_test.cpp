// Tests of sim/os/background_worker: jobs run in the order posted, their
// results and exceptions come back through their futures, and a worker
// destroyed with jobs queued frees what they hold without running them.

#include "sim/os/background_worker.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <memory>
#include <stdexcept>
#include <thread>
#include <vector>

namespace rowsim {
namespace {

TEST(BackgroundWorker, RunsJobsInOrderAndHandsBackTheirResults) {
  BackgroundWorker worker;
  std::vector<int> order;  // written by the worker only, read after its jobs
  std::vector<std::future<int>> results;
  for (int i = 0; i < 20; ++i) {
    results.push_back(worker.post([i, &order] {
      order.push_back(i);
      return i * i;
    }));
  }
  for (int i = 0; i < 20; ++i) EXPECT_EQ(results[static_cast<std::size_t>(i)].get(), i * i);
  ASSERT_EQ(order.size(), 20u);
  for (int i = 0; i < 20; ++i) EXPECT_EQ(order[static_cast<std::size_t>(i)], i);
}

TEST(BackgroundWorker, AJobsExceptionComesBackThroughItsFuture) {
  BackgroundWorker worker;
  std::future<int> failed = worker.post([]() -> int { throw std::runtime_error("no tile"); });
  EXPECT_THROW(failed.get(), std::runtime_error);
  EXPECT_EQ(worker.post([] { return 3; }).get(), 3);  // the worker goes on
}

TEST(BackgroundWorker, QueuedJobsAreFreedUnrunWhenTheWorkerGoes) {
  auto held = std::make_shared<int>(1);
  std::promise<void> release;  // lets the job in progress end, once the worker is going
  std::thread releaser;
  {
    BackgroundWorker worker;
    std::promise<void> started;
    std::shared_future<void> released = release.get_future().share();
    worker.post([&started, released] {
      started.set_value();
      released.wait();
    });
    worker.post([held] { *held = 2; });
    started.get_future().wait();
    EXPECT_EQ(held.use_count(), 2);  // the queued job holds it
    // The worker's end waits for the job in progress: released shortly.
    releaser = std::thread([&release] {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      release.set_value();
    });
  }
  releaser.join();
  EXPECT_EQ(held.use_count(), 1);  // freed with the worker
  EXPECT_EQ(*held, 1);             // and never run
}

}  // namespace
}  // namespace rowsim
