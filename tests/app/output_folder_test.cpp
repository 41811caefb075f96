// Tests of sim/app/output_folder: a run's folder appears whole or not at
// all. A committed folder replaces an older rowsim output whole; anything
// rowsim did not make is refused and left as it was; an uncommitted folder
// leaves neither the target nor its staging folder behind.

#include "sim/app/output_folder.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include "sim/core/input_error.hpp"
#include "tests/support/temp_folder_test.hpp"

namespace rowsim::app {
namespace {

namespace fs = std::filesystem;

// dir_ (a folder of the test's own) is the parent of the output folders.
class OutputFolderTest : public test::TempFolderTest {
 protected:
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

  // A complete rowsim output at `target` holding summary.json = text.
  static void makeOutput(const fs::path& target, const std::string& text) {
    OutputFolder out(target, "run");
    writeFile(out.staging() / "summary.json", text);
    out.commit();
  }
  static std::string host() {
    char name[256] = {0};
    ::gethostname(name, sizeof name - 1);
    return name;
  }
};

const std::string kMarker = OutputFolder::markerName();

TEST_F(OutputFolderTest, StagingIsBesideTheTargetAndHidden) {
  const fs::path target = dir_ / "run";
  OutputFolder out(target, "run");
  EXPECT_EQ(out.target(), target);
  EXPECT_EQ(out.staging().parent_path(), dir_);
  EXPECT_EQ(out.staging().filename().string().rfind(".run.partial-", 0), 0u);
  EXPECT_TRUE(fs::is_directory(out.staging()));
  EXPECT_FALSE(fs::exists(target));  // nothing that looks complete yet
}

TEST_F(OutputFolderTest, CommitMovesTheFolderIntoPlace) {
  const fs::path target = dir_ / "nested" / "run";  // the parent is created too
  {
    OutputFolder out(target, "run");
    writeFile(out.staging() / "summary.json", "{}");
    fs::create_directory(out.staging() / "plots");
    writeFile(out.staging() / "plots" / "a.png", "png");
    out.commit();
  }
  EXPECT_EQ(entries(target), (std::set<std::string>{"summary.json", "plots", kMarker}));
  EXPECT_TRUE(OutputFolder::isComplete(target));
  EXPECT_EQ(readFile(target / "plots" / "a.png"), "png");
  EXPECT_EQ(entries(dir_ / "nested"), std::set<std::string>{"run"});  // no staging left
}

TEST_F(OutputFolderTest, CommittedFolderReplacesAnOlderOutputWhole) {
  const fs::path target = dir_ / "run";
  {
    OutputFolder out(target, "run");
    fs::create_directories(out.staging() / "old_plots");
    writeFile(out.staging() / "summary.json", "old");
    writeFile(out.staging() / "stale.csv", "from the older run");
    writeFile(out.staging() / "old_plots" / "b.png", "old");
    out.commit();
  }
  {
    OutputFolder out(target, "run");
    writeFile(out.staging() / "summary.json", "new");
    writeFile(out.staging() / "trace.csv", "t_s");
    out.commit();
  }
  // Only the new run's files: nothing of the older run survives beside them.
  EXPECT_EQ(entries(target), (std::set<std::string>{"summary.json", "trace.csv", kMarker}));
  EXPECT_EQ(readFile(target / "summary.json"), "new");
  // Neither the staging folder nor the older folder moved aside is left.
  EXPECT_EQ(entries(dir_), std::set<std::string>{"run"});
}

TEST_F(OutputFolderTest, AFolderRowsimDidNotMakeIsRefusedAndKept) {
  const fs::path target = dir_ / "data";
  fs::create_directories(target);
  writeFile(target / "thesis.tex", "x");
  EXPECT_THROW(OutputFolder(target, "run"), InputError);
  EXPECT_EQ(readFile(target / "thesis.tex"), "x");
  EXPECT_EQ(entries(dir_), std::set<std::string>{"data"});  // no staging folder either
}

TEST_F(OutputFolderTest, AUserFileAddedToAnOutputIsNeverDeleted) {
  const fs::path target = dir_ / "run";
  makeOutput(target, "old");
  writeFile(target / "notes.txt", "my notes on this run");
  try {
    OutputFolder out(target, "run");
    FAIL() << "a folder holding a file rowsim did not write was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("notes.txt"), std::string::npos) << e.what();
  }
  EXPECT_EQ(readFile(target / "notes.txt"), "my notes on this run");
}

TEST_F(OutputFolderTest, AFileASymlinkAndADeviceAreRefused) {
  writeFile(dir_ / "afile.txt", "keep");
  EXPECT_THROW(OutputFolder(dir_ / "afile.txt", "run"), InputError);
  EXPECT_EQ(readFile(dir_ / "afile.txt"), "keep");

  // A link to a complete output is still a link: never followed.
  makeOutput(dir_ / "real", "old");
  fs::create_directory_symlink(dir_ / "real", dir_ / "link");
  EXPECT_THROW(OutputFolder(dir_ / "link", "run"), InputError);
  EXPECT_TRUE(fs::is_symlink(dir_ / "link"));
  EXPECT_EQ(readFile(dir_ / "real" / "summary.json"), "old");

  EXPECT_THROW(OutputFolder("/dev/null", "run"), InputError);
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
  EXPECT_THROW(OutputFolder("/", "run"), InputError);
}

TEST_F(OutputFolderTest, StalePartialsOfDeadProcessesAreRemovedOthersKept) {
  const pid_t dead = ::fork();
  if (dead == 0) _exit(0);
  ::waitpid(dead, nullptr, 0);  // reaped: no process has this id now
  const std::string prefix = ".run.partial-" + host() + ".";
  const fs::path stale = dir_ / (prefix + std::to_string(dead));
  const fs::path live = dir_ / (prefix + std::to_string(::getppid()));
  const fs::path other_host = dir_ / (".run.partial-elsewhere." + std::to_string(dead));
  for (const auto& p : {stale, live, other_host}) fs::create_directories(p);
  writeFile(stale / "trace.csv", "half a run");
  {
    OutputFolder out(dir_ / "run", "run");
    EXPECT_FALSE(fs::exists(stale));
    EXPECT_TRUE(fs::exists(live));        // its run may still be going
    EXPECT_TRUE(fs::exists(other_host));  // a shared folder: not ours to judge
  }
}

TEST_F(OutputFolderTest, DestroyedUncommittedFolderLeavesNothingBehind) {
  const fs::path target = dir_ / "run";
  fs::path staging;
  {
    OutputFolder out(target, "run");
    staging = out.staging();
    writeFile(out.staging() / "trace.csv", "half a run");
    // A failed run: out goes away without commit().
  }
  EXPECT_FALSE(fs::exists(target));
  EXPECT_FALSE(fs::exists(staging));
  EXPECT_TRUE(entries(dir_).empty());
}

TEST_F(OutputFolderTest, DestroyedUncommittedFolderKeepsTheOlderRun) {
  const fs::path target = dir_ / "run";
  makeOutput(target, "old");
  {
    OutputFolder out(target, "run");
    writeFile(out.staging() / "summary.json", "new, incomplete");
  }
  EXPECT_EQ(readFile(target / "summary.json"), "old");
  EXPECT_EQ(entries(dir_), std::set<std::string>{"run"});
}

TEST_F(OutputFolderTest, TrailingSlashNamesTheSameFolder) {
  OutputFolder out(dir_.string() + "/run/", "run");
  EXPECT_EQ(out.target(), dir_ / "run");
  out.commit();
  EXPECT_TRUE(fs::is_directory(dir_ / "run"));
}

// A sweep whose cases run on a cluster: its folder is committed open, the
// tasks add to its open folders, and sealing lists what they wrote.
TEST_F(OutputFolderTest, AnOpenFolderTakesItsTasksFilesAndIsSealedAfterwards) {
  const fs::path target = dir_ / "sweep";
  {
    OutputFolder out(target, "sweep");
    fs::create_directories(out.staging() / "cluster");
    writeFile(out.staging() / "cluster" / "plan.json", "{}");
    out.commit({"cases/", "cluster/"});
  }
  fs::create_directories(target / "cases" / "000");
  writeFile(target / "cases" / "000" / "trace.csv", "t_s\n");
  writeFile(target / "cluster" / "task-1_0.out", "");
  // Replaceable: all it holds is listed or lies in an open folder.
  EXPECT_NO_THROW(OutputFolder(target, "sweep"));
  writeFile(target / "notes.txt", "mine");
  EXPECT_THROW(OutputFolder(target, "sweep"), InputError);  // not rowsim's, not in an open folder
  fs::remove(target / "notes.txt");

  OutputFolder::seal(target);
  EXPECT_NO_THROW(OutputFolder(target, "sweep"));
  writeFile(target / "cases" / "stray.csv", "mine");
  EXPECT_THROW(OutputFolder(target, "sweep"), InputError);  // sealed: cases/ is closed
  fs::remove(target / "cases" / "stray.csv");

  OutputFolder::reopen(target, {"cases/"});
  writeFile(target / "cases" / ".001.result.json", "{}");
  EXPECT_NO_THROW(OutputFolder(target, "sweep"));
}

}  // namespace
}  // namespace rowsim::app
