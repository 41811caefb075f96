// The ray queue answers each ray as a cast made in turn would, whether the
// rays are cast at once or on the queue's own thread, however the caller's
// reads and settles fall.

#include "sim/world/ray_queue.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <random>
#include <thread>
#include <vector>

namespace rowsim::world {
namespace {

// A ray's answer made from its query alone: its origin's x as the distance.
RayAnswer echo(const RayQuery& ray) {
  RayAnswer a;
  a.hit = ray.mask != 0;
  a.distance_m = ray.origin_W.x();
  return a;
}

RayQuery ray(std::int64_t n) {
  return {Eigen::Vector3d(static_cast<double>(n), 0, 0), Eigen::Vector3d(0, 0, -1), 1.0, 1};
}

TEST(RayQueue, AnswersInTurnCastAtOnce) {
  RayQueue queue(echo);
  for (std::int64_t n = 0; n < 20; ++n) EXPECT_EQ(queue.ask(ray(n)), n);
  for (std::int64_t n = 0; n < 20; n += 3) EXPECT_EQ(queue.answer(n).distance_m, n);
}

TEST(RayQueue, AnswersOnItsOwnThreadAreThoseOfCastsInTurn) {
  // Reads and settles at random points, as faces' ends and scenery changes fall.
  std::mt19937_64 rng(7);
  RayQueue queue(echo);
  queue.castOnOwnThread();
  std::int64_t asked = 0, read = 0;
  for (int round = 0; round < 2000; ++round) {
    const int more = static_cast<int>(rng() % 40);
    for (int k = 0; k < more; ++k, ++asked) ASSERT_EQ(queue.ask(ray(asked)), asked);
    switch (rng() % 3) {
      case 0:
        queue.settle();
        break;
      case 1:
        while (read < asked) {
          ASSERT_EQ(queue.answer(read).distance_m, static_cast<double>(read));
          read += 1 + static_cast<std::int64_t>(rng() % 3);
        }
        break;
      default:
        break;  // leave them in flight
    }
  }
  for (; read < asked; ++read) ASSERT_EQ(queue.answer(read).distance_m, static_cast<double>(read));
}

TEST(RayQueue, SettleReturnsWithNoCastInFlight) {
  // What a cast reads may change once settle() has returned: no cast runs
  // past it.
  std::atomic<int> in_cast{0};
  std::atomic<bool> overlapped{false};
  std::atomic<bool> changing{false};
  RayQueue queue([&](const RayQuery& r) {
    ++in_cast;
    if (changing.load()) overlapped = true;
    std::this_thread::yield();
    --in_cast;
    return echo(r);
  });
  queue.castOnOwnThread();
  std::int64_t asked = 0;
  for (int round = 0; round < 300; ++round) {
    for (int k = 0; k < 13; ++k) queue.ask(ray(asked++));
    queue.settle();
    changing = true;
    EXPECT_EQ(in_cast.load(), 0);
    changing = false;
  }
  EXPECT_FALSE(overlapped.load());
}

}  // namespace
}  // namespace rowsim::world
