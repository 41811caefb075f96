#include "sim/os/forked_call.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <cstdlib>
#include <stdexcept>
#include <string>

namespace rowsim {
namespace {

using Outcome = ForkedCallResult::Outcome;

// Generous for a child that answers at once, even on a loaded CI machine.
constexpr std::chrono::milliseconds kAmpleLimit{20000};

TEST(ForkedCall, HandsBackWhatTheFunctionReturns) {
  const ForkedCallResult result = callForked([] { return std::string("answer"); }, kAmpleLimit);
  EXPECT_EQ(result.outcome, Outcome::kReturned);
  EXPECT_EQ(result.bytes, "answer");
}

TEST(ForkedCall, AnAnswerLargerThanThePipeArrivesWhole) {
  // 8 MiB, far more than a pipe's 64 KiB buffer: the parent must read while
  // the child writes.
  const std::string big(8u << 20, 'x');
  const ForkedCallResult result = callForked([&big] { return big; }, kAmpleLimit);
  ASSERT_EQ(result.outcome, Outcome::kReturned);
  EXPECT_EQ(result.bytes, big);
}

TEST(ForkedCall, AnExceptionComesBackAsItsMessage) {
  const ForkedCallResult result =
      callForked([]() -> std::string { throw std::runtime_error("bad file"); }, kAmpleLimit);
  EXPECT_EQ(result.outcome, Outcome::kThrew);
  EXPECT_EQ(result.bytes, "bad file");
}

TEST(ForkedCall, ACrashKillsOnlyTheChild) {
  const ForkedCallResult result = callForked(
      []() -> std::string {
        ::raise(SIGSEGV);
        return "not reached";
      },
      kAmpleLimit);
  EXPECT_EQ(result.outcome, Outcome::kDied);
  EXPECT_TRUE(result.status.signalled);
  EXPECT_EQ(result.status.code, SIGSEGV);
}

TEST(ForkedCall, AnAbortKillsOnlyTheChild) {
  const ForkedCallResult result = callForked([]() -> std::string { std::abort(); }, kAmpleLimit);
  EXPECT_EQ(result.outcome, Outcome::kDied);
  EXPECT_TRUE(result.status.signalled);
  EXPECT_EQ(result.status.code, SIGABRT);
}

TEST(ForkedCall, AnExitWithoutAnswerIsADeath) {
  const ForkedCallResult result = callForked([]() -> std::string { _exit(7); }, kAmpleLimit);
  EXPECT_EQ(result.outcome, Outcome::kDied);
  EXPECT_FALSE(result.status.signalled);
  EXPECT_EQ(result.status.code, 7);
}

TEST(ForkedCall, AFunctionThatNeverReturnsIsKilledAtTheLimit) {
  const auto start = std::chrono::steady_clock::now();
  const ForkedCallResult result = callForked(
      []() -> std::string {
        for (;;) ::pause();
      },
      std::chrono::milliseconds(300));
  const auto took = std::chrono::steady_clock::now() - start;
  EXPECT_EQ(result.outcome, Outcome::kTimedOut);
  EXPECT_GE(took, std::chrono::milliseconds(300));
  EXPECT_LT(took, std::chrono::seconds(3));  // the limit, plus kill and reap
}

}  // namespace
}  // namespace rowsim
