#include "sim/process/executable_search.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "tests/support/scoped_environment.hpp"

namespace rowsim {
namespace {

// A PATH of folders made for the test: one with an executable "tool", one
// with a non-executable "tool" and a folder named "tool" (both skipped).
class ExecutableSearchTest : public ::testing::Test {
 protected:
  void SetUp() override {
    // One folder per test: CTest may run the tests of this fixture at once.
    root_ = std::filesystem::path(::testing::TempDir()) /
            ("executable_search_" +
             std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    std::filesystem::create_directories(root_ / "decoys" / "tool");
    std::filesystem::create_directories(root_ / "bin");
    std::ofstream(root_ / "decoys" / "plain") << "#!/bin/sh\n";
    std::ofstream(root_ / "bin" / "tool") << "#!/bin/sh\n";
    std::filesystem::permissions(root_ / "bin" / "tool", std::filesystem::perms::owner_all);
  }
  void TearDown() override { std::filesystem::remove_all(root_); }

  std::filesystem::path root_;
};

TEST_F(ExecutableSearchTest, FindsTheFirstExecutableFileOnThePath) {
  const ScopedEnvironment path("PATH",
                               (root_ / "decoys").string() + ":" + (root_ / "bin").string());
  EXPECT_EQ(findExecutable("tool"), (root_ / "bin" / "tool").string());
  EXPECT_EQ(findExecutable("plain"), std::nullopt);  // not executable
  EXPECT_EQ(findExecutable("absent"), std::nullopt);
}

TEST_F(ExecutableSearchTest, TakesANameWithASlashAsAPath) {
  const ScopedEnvironment path("PATH", "");
  EXPECT_EQ(findExecutable((root_ / "bin" / "tool").string()), (root_ / "bin" / "tool").string());
  EXPECT_EQ(findExecutable((root_ / "bin" / "absent").string()), std::nullopt);
}

TEST(ExecutableSearch, FindsAShellOnTheSystemPathAndRejectsAnEmptyName) {
  EXPECT_TRUE(findExecutable("sh").has_value());
  EXPECT_THROW(findExecutable(""), std::invalid_argument);
}

}  // namespace
}  // namespace rowsim
