// Tests of sim/app/output_folder: a run's folder appears whole or not at
// all. A committed folder replaces an older one whole; an uncommitted one
// leaves neither the target nor its staging folder behind.

#include "sim/app/output_folder.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <string>

namespace rowsim::app {
namespace {

namespace fs = std::filesystem;

class OutputFolderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    parent_ = fs::temp_directory_path() /
              ("rowsim_output_folder_test_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(parent_);
    fs::create_directories(parent_);
  }
  void TearDown() override { fs::remove_all(parent_); }

  // Names of the entries of a folder.
  static std::set<std::string> entries(const fs::path& dir) {
    std::set<std::string> names;
    for (const auto& e : fs::directory_iterator(dir)) names.insert(e.path().filename().string());
    return names;
  }
  static void writeFile(const fs::path& file, const std::string& text) {
    std::ofstream(file) << text;
  }
  static std::string readFile(const fs::path& file) {
    std::ifstream in(file);
    return std::string(std::istreambuf_iterator<char>(in), {});
  }

  fs::path parent_;
};

TEST_F(OutputFolderTest, StagingIsBesideTheTargetAndHidden) {
  const fs::path target = parent_ / "run";
  OutputFolder out(target);
  EXPECT_EQ(out.target(), target);
  EXPECT_EQ(out.staging().parent_path(), parent_);
  EXPECT_EQ(out.staging().filename().string().rfind(".run.partial-", 0), 0u);
  EXPECT_TRUE(fs::is_directory(out.staging()));
  EXPECT_FALSE(fs::exists(target));  // nothing that looks complete yet
}

TEST_F(OutputFolderTest, CommitMovesTheFolderIntoPlace) {
  const fs::path target = parent_ / "nested" / "run";  // the parent is created too
  {
    OutputFolder out(target);
    writeFile(out.staging() / "summary.json", "{}");
    fs::create_directory(out.staging() / "plots");
    writeFile(out.staging() / "plots" / "a.png", "png");
    out.commit();
  }
  EXPECT_EQ(entries(target), (std::set<std::string>{"summary.json", "plots"}));
  EXPECT_EQ(readFile(target / "plots" / "a.png"), "png");
  EXPECT_EQ(entries(parent_ / "nested"), std::set<std::string>{"run"});  // no staging left
}

TEST_F(OutputFolderTest, CommittedFolderReplacesAnOlderOneWhole) {
  const fs::path target = parent_ / "run";
  fs::create_directories(target / "old_plots");
  writeFile(target / "summary.json", "old");
  writeFile(target / "stale.csv", "from the older run");
  writeFile(target / "old_plots" / "b.png", "old");
  {
    OutputFolder out(target);
    writeFile(out.staging() / "summary.json", "new");
    writeFile(out.staging() / "trace.csv", "t_s");
    out.commit();
  }
  // Only the new run's files: nothing of the older run survives beside them.
  EXPECT_EQ(entries(target), (std::set<std::string>{"summary.json", "trace.csv"}));
  EXPECT_EQ(readFile(target / "summary.json"), "new");
  // Neither the staging folder nor the older folder moved aside is left.
  EXPECT_EQ(entries(parent_), std::set<std::string>{"run"});
}

TEST_F(OutputFolderTest, DestroyedUncommittedFolderLeavesNothingBehind) {
  const fs::path target = parent_ / "run";
  fs::path staging;
  {
    OutputFolder out(target);
    staging = out.staging();
    writeFile(out.staging() / "trace.csv", "half a run");
    // A failed run: out goes away without commit().
  }
  EXPECT_FALSE(fs::exists(target));
  EXPECT_FALSE(fs::exists(staging));
  EXPECT_TRUE(entries(parent_).empty());
}

TEST_F(OutputFolderTest, DestroyedUncommittedFolderKeepsTheOlderRun) {
  const fs::path target = parent_ / "run";
  fs::create_directories(target);
  writeFile(target / "summary.json", "old");
  {
    OutputFolder out(target);
    writeFile(out.staging() / "summary.json", "new, incomplete");
  }
  EXPECT_EQ(readFile(target / "summary.json"), "old");
  EXPECT_EQ(entries(parent_), std::set<std::string>{"run"});
}

TEST_F(OutputFolderTest, TrailingSlashNamesTheSameFolder) {
  OutputFolder out(parent_.string() + "/run/");
  EXPECT_EQ(out.target(), parent_ / "run");
  out.commit();
  EXPECT_TRUE(fs::is_directory(parent_ / "run"));
}

}  // namespace
}  // namespace rowsim::app
