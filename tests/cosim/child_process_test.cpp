// ChildProcess: pipes both ways, bounded and interruptible reads, how a
// child ended, stderr passed through prefixed, no SIGPIPE, and a child that
// is always ended and reaped, even one that ignores SIGTERM.

#include "sim/process/child_process.hpp"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include "sim/os/interrupt.hpp"
#include "tests/support/deadline.hpp"
#include "tests/support/temp_folder_test.hpp"

namespace rowsim {
namespace {

using Clock = std::chrono::steady_clock;

using test::in;

bool processExists(pid_t pid) { return ::kill(pid, 0) == 0 || errno != ESRCH; }

// Everything the child writes to stdout until it closes it.
std::string readAll(ChildProcess& child, double timeout_s) {
  std::string text;
  std::uint8_t buffer[256];
  for (;;) {
    const ReadResult r = child.readSome(buffer, sizeof buffer, in(timeout_s));
    if (r.status != StreamStatus::kOk) break;
    text.append(reinterpret_cast<char*>(buffer), r.bytes);
  }
  return text;
}

TEST(ChildProcess, BytesGoInAndComeBackOut) {
  ChildProcess cat({"cat"}, "[cat] ");
  const std::string message = "one\0two\nthree";
  ASSERT_EQ(
      cat.writeAll(reinterpret_cast<const std::uint8_t*>(message.data()), message.size(), in(5)),
      StreamStatus::kOk);
  cat.closeStdin();
  EXPECT_EQ(readAll(cat, 5), message);
  const auto started = Clock::now();
  cat.close(std::chrono::milliseconds(2000));
  EXPECT_LT(Clock::now() - started, std::chrono::seconds(1)) << "cat ends at the end of its input";
  ASSERT_TRUE(cat.poll());
  EXPECT_EQ(cat.poll()->describe(), "exited with status 0");
}

TEST(ChildProcess, AReadGivesUpAtItsDeadline) {
  ChildProcess sleeper({"sleep", "30"}, "");
  std::uint8_t byte;
  const auto started = Clock::now();
  EXPECT_EQ(sleeper.readSome(&byte, 1, in(0.3)).status, StreamStatus::kTimedOut);
  const double waited_s = std::chrono::duration<double>(Clock::now() - started).count();
  EXPECT_GE(waited_s, 0.29);
  EXPECT_LT(waited_s, 1.0);
}

TEST(ChildProcess, SaysHowTheChildEnded) {
  {
    ChildProcess child({"sh", "-c", "exit 3"}, "");
    std::uint8_t byte;
    EXPECT_EQ(child.readSome(&byte, 1, in(5)).status, StreamStatus::kClosed);
    EXPECT_EQ(child.describeEnd(), "the process exited with status 3");
  }
  {
    ChildProcess child({"sh", "-c", "kill -SEGV $$"}, "");
    std::uint8_t byte;
    EXPECT_EQ(child.readSome(&byte, 1, in(5)).status, StreamStatus::kClosed);
    EXPECT_EQ(child.describeEnd(), "the process was killed by signal 11 (Segmentation fault)");
  }
  {
    ChildProcess child({"sh", "-c", "exec 1>&-; sleep 30"}, "");
    std::uint8_t byte;
    EXPECT_EQ(child.readSome(&byte, 1, in(5)).status, StreamStatus::kClosed);
    EXPECT_EQ(child.describeEnd(), "the process closed its stdout and is still running");
  }
}

TEST(ChildProcess, TheDestructorEndsAndReapsEvenAChildIgnoringSigterm) {
  pid_t pid = 0;
  const auto started = Clock::now();
  {
    ChildProcess stubborn({"sh", "-c", "trap '' TERM; exec sleep 30"}, "");
    pid = stubborn.pid();
    // Let sh install its trap before the destructor's SIGTERM.
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  const double took_s = std::chrono::duration<double>(Clock::now() - started).count();
  EXPECT_FALSE(processExists(pid)) << "killed and reaped: not even a zombie is left";
  EXPECT_LT(took_s, 0.2 + 0.5 + 0.5) << "SIGKILL follows SIGTERM after the grace";
}

TEST(ChildProcess, AWriteToAChildThatIsGoneIsClosedNotSigpipe) {
  ChildProcess child({"true"}, "");
  for (int i = 0; i < 500 && !child.poll(); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ASSERT_TRUE(child.poll());
  const std::string data(100000, 'x');
  EXPECT_EQ(child.writeAll(reinterpret_cast<const std::uint8_t*>(data.data()), data.size(), in(5)),
            StreamStatus::kClosed);
  sigset_t pending;
  sigpending(&pending);
  EXPECT_FALSE(sigismember(&pending, SIGPIPE)) << "no SIGPIPE left pending either";
}

TEST(ChildProcess, AWriteToAChildThatDoesNotReadGivesUpAtItsDeadline) {
  ChildProcess sleeper({"sleep", "30"}, "");
  const std::string data(1 << 20, 'x');  // more than a pipe holds
  EXPECT_EQ(
      sleeper.writeAll(reinterpret_cast<const std::uint8_t*>(data.data()), data.size(), in(0.3)),
      StreamStatus::kTimedOut);
}

TEST(ChildProcess, StderrIsPassedThroughLineByLineWithThePrefix) {
  const test::TempFolder scratch("child_stderr");
  const std::string path = (scratch.path() / "stderr.txt").string();
  const int file = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  ASSERT_GE(file, 0);
  const int saved = dup(STDERR_FILENO);
  dup2(file, STDERR_FILENO);
  {
    ChildProcess child({"sh", "-c", "echo one >&2; printf 'two\\nthree' >&2"}, "[ctl] ");
    std::uint8_t byte;
    child.readSome(&byte, 1, in(5));
  }
  dup2(saved, STDERR_FILENO);
  close(saved);
  close(file);
  std::ifstream in_file(path);
  std::stringstream text;
  text << in_file.rdbuf();
  EXPECT_EQ(text.str(), "[ctl] one\n[ctl] two\n[ctl] three\n");
}

TEST(ChildProcess, AProgramThatDoesNotExistIsReportedByName) {
  try {
    ChildProcess missing({"rowsim-no-such-program"}, "");
    ADD_FAILURE() << "started";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()),
              "cannot start 'rowsim-no-such-program': no executable of that name on PATH");
  }
}

// In a forked copy of the test: a signal sets the interrupt flag for good.
TEST(ChildProcessDeathTest, ASignalEndsAWaitWithinItsSliceAndTheChildIsReaped) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(
      {
        installInterruptHandlers();
        pid_t pid = 0;
        const auto started = Clock::now();
        try {
          ChildProcess sleeper({"sleep", "30"}, "");
          pid = sleeper.pid();
          std::thread([] {
            std::this_thread::sleep_for(std::chrono::milliseconds(200));
            ::kill(::getpid(), SIGTERM);
          }).detach();
          std::uint8_t byte;
          sleeper.readSome(&byte, 1, in(20));
          std::_Exit(3);  // the wait did not see the signal
        } catch (const Interrupted& e) {
          const double took_s = std::chrono::duration<double>(Clock::now() - started).count();
          std::_Exit(e.signalNumber() == SIGTERM && took_s < 1.5 && !processExists(pid) ? 0 : 4);
        }
      },
      ::testing::ExitedWithCode(0), "");
}

}  // namespace
}  // namespace rowsim
