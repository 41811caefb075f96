// Tests of sim/app/files/output_folder: a run's folder appears whole or not at
// all. A committed folder replaces an older rowsim output whole; anything
// rowsim did not make is refused and left as it was; an uncommitted folder
// leaves neither the target nor its staging folder behind.

#include "sim/app/files/output_folder.hpp"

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
  // A process id that no process has now (a child, ended and reaped).
  static pid_t deadPid() {
    const pid_t dead = ::fork();
    if (dead == 0) _exit(0);
    ::waitpid(dead, nullptr, 0);
    return dead;
  }
  // The proof a staging folder of process `pid` on `host_name` carries.
  static void writeProof(const fs::path& folder, const std::string& name,
                         const std::string& host_name, pid_t pid) {
    writeFile(folder / OutputFolder::stagingProofName(),
              R"({"staging": ")" + name + R"(", "host": ")" + host_name + R"(", "pid": )" +
                  std::to_string(pid) + "}");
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
  const pid_t dead = deadPid();
  const std::string prefix = ".run.partial-" + host() + ".";
  const fs::path stale = dir_ / (prefix + std::to_string(dead));
  const fs::path live = dir_ / (prefix + std::to_string(::getppid()));
  const fs::path other_host = dir_ / (".run.partial-elsewhere." + std::to_string(dead));
  for (const auto& p : {stale, live, other_host}) fs::create_directories(p);
  writeProof(stale, stale.filename().string(), host(), dead);
  writeProof(live, live.filename().string(), host(), ::getppid());
  writeProof(other_host, other_host.filename().string(), "elsewhere", dead);
  writeFile(stale / "trace.csv", "half a run");
  {
    OutputFolder out(dir_ / "run", "run");
    EXPECT_FALSE(fs::exists(stale));
    EXPECT_TRUE(fs::exists(live));        // its run may still be going
    EXPECT_TRUE(fs::exists(other_host));  // a shared folder: not ours to judge
  }
}

// Clean-up by name alone deleted users' folders: only a proof naming the
// very folder, written when rowsim made it, lets it go.
TEST_F(OutputFolderTest, AFolderMerelyNamedLikeAStagingFolderIsKept) {
  const pid_t dead = deadPid();
  const std::string prefix = ".run.partial-" + host() + ".";
  const fs::path users = dir_ / (prefix + std::to_string(dead));  // mkdir by hand
  fs::create_directories(users);
  writeFile(users / "f", "d");
  const fs::path output = dir_ / (prefix + std::to_string(dead) + "0");  // rowsim run --out it
  makeOutput(output, "a user's run");
  const fs::path aside = dir_ / (prefix + std::to_string(dead) + ".old");  // complete, named so
  makeOutput(aside, "another run");
  const fs::path copied = dir_ / (prefix + std::to_string(dead) + "1");  // a proof of elsewhere
  fs::create_directories(copied);
  writeProof(copied, "somewhere-else", host(), dead);
  const fs::path huge = dir_ / (prefix + "99999999999999999999");
  fs::create_directories(huge);
  EXPECT_NO_THROW(makeOutput(dir_ / "run", "new"));  // once std::stol's overflow
  EXPECT_EQ(readFile(users / "f"), "d");
  EXPECT_EQ(readFile(output / "summary.json"), "a user's run");
  EXPECT_EQ(readFile(aside / "summary.json"), "another run");
  EXPECT_TRUE(fs::exists(copied));
  EXPECT_TRUE(fs::exists(huge));
  EXPECT_EQ(readFile(dir_ / "run" / "summary.json"), "new");
}

// A run on a file system without atomic exchange moves the older output
// aside first; if it dies before the new one takes its place, the next run
// puts the older one back rather than deleting it, and a failing next run
// then still leaves it there.
TEST_F(OutputFolderTest, AnOlderOutputMovedAsideByADeadRunIsPutBack) {
  const pid_t dead = deadPid();
  const fs::path target = dir_ / "run";
  makeOutput(target, "old");
  const fs::path aside = dir_ / (".run.partial-" + host() + "." + std::to_string(dead) + ".old");
  writeProof(target, aside.filename().string(), host(), dead);
  fs::rename(target, aside);  // where the dead run left it
  {
    OutputFolder out(target, "run");
    writeFile(out.staging() / "summary.json", "new, then the run fails");
    EXPECT_EQ(readFile(target / "summary.json"), "old");
  }
  EXPECT_EQ(readFile(target / "summary.json"), "old");
  EXPECT_FALSE(fs::exists(aside));
  EXPECT_NO_THROW(OutputFolder(target, "run"));  // a complete output again, replaceable
}

TEST_F(OutputFolderTest, CommittedOutputsHoldNoStagingProof) {
  makeOutput(dir_ / "run", "old");
  EXPECT_FALSE(fs::exists(dir_ / "run" / OutputFolder::stagingProofName()));
  makeOutput(dir_ / "run", "new");  // replaced by exchange
  EXPECT_FALSE(fs::exists(dir_ / "run" / OutputFolder::stagingProofName()));
  EXPECT_EQ(entries(dir_), std::set<std::string>{"run"});
}

TEST_F(OutputFolderTest, AFailedRunRemovesTheParentFoldersItMade) {
  fs::create_directories(dir_ / "new");
  writeFile(dir_ / "new" / "keep.txt", "x");
  {
    OutputFolder out(dir_ / "new" / "a" / "b" / "o", "run");
    EXPECT_TRUE(fs::is_directory(dir_ / "new" / "a" / "b"));
  }
  EXPECT_EQ(entries(dir_ / "new"), std::set<std::string>{"keep.txt"});
  {
    OutputFolder out(dir_ / "fresh" / "o", "run");
    out.commit();
  }
  EXPECT_TRUE(OutputFolder::isComplete(dir_ / "fresh" / "o"));  // a committed run keeps them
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
const std::vector<OpenFolder> kOpen = {
    {"cases/", {"[0-9]{3}"}, {"\\.[0-9]{3}\\.result\\.json"}},
    {"cluster/", {}, {"plan\\.json", "task-[0-9]+_[0-9]+\\.out"}}};

TEST_F(OutputFolderTest, AnOpenFolderTakesItsTasksFilesAndIsSealedAfterwards) {
  const fs::path target = dir_ / "sweep";
  {
    OutputFolder out(target, "sweep");
    fs::create_directories(out.staging() / "cluster");
    fs::create_directories(out.staging() / "cases");
    writeFile(out.staging() / "cluster" / "plan.json", "{}");
    out.commit(kOpen);
  }
  makeOutput(target / "cases" / "000", "case 0");
  writeFile(target / "cases" / ".000.result.json", "{}");
  writeFile(target / "cluster" / "task-1_0.out", "");
  // Replaceable: all it holds is listed or what its tasks write.
  EXPECT_NO_THROW(OutputFolder(target, "sweep"));
  writeFile(target / "notes.txt", "mine");
  EXPECT_THROW(OutputFolder(target, "sweep"), InputError);  // not rowsim's, not in an open folder
  fs::remove(target / "notes.txt");

  EXPECT_TRUE(OutputFolder::seal(target).empty());
  EXPECT_NO_THROW(OutputFolder(target, "sweep"));
  writeFile(target / "cases" / ".001.result.json", "{}");
  EXPECT_THROW(OutputFolder(target, "sweep"), InputError);  // sealed: cases/ is closed

  OutputFolder::reopen(target, kOpen);
  EXPECT_NO_THROW(OutputFolder(target, "sweep"));
}

// `echo n > Y/cases/notes.txt` in an unfinished Slurm sweep: the next
// --out Y deleted it, and --collect adopted it into the marker.
TEST_F(OutputFolderTest, AStrangerInAnOpenFolderIsKeptAndNotAdopted) {
  const fs::path target = dir_ / "sweep";
  {
    OutputFolder out(target, "sweep");
    fs::create_directories(out.staging() / "cases");
    fs::create_directories(out.staging() / "cluster");
    out.commit(kOpen);
  }
  makeOutput(target / "cases" / "000", "case 0");
  writeFile(target / "cases" / "notes.txt", "n");
  try {
    OutputFolder out(target, "run");
    FAIL() << "a sweep folder holding a user's file in cases/ was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cases/notes.txt"), std::string::npos) << e.what();
  }
  // A file added inside a finished case's own folder, a folder of the user's.
  writeFile(target / "cases" / "000" / "mine.csv", "m");
  fs::create_directories(target / "cluster" / "my_logs");
  writeFile(target / "cluster" / "my_logs" / "a", "a");
  writeFile(target / "cluster" / "task-1_0.out", "");
  // What the collector itself adds as it seals (sweep.csv) is rowsim's.
  writeFile(target / "sweep.csv", "case");
  fs::create_directories(target / "plots");
  writeFile(target / "plots" / "bode.png", "png");
  const std::vector<std::string> strangers = OutputFolder::seal(target, {"sweep.csv", "plots"});
  EXPECT_EQ(std::set<std::string>(strangers.begin(), strangers.end()),
            (std::set<std::string>{"cases/notes.txt", "cases/000/mine.csv", "cluster/my_logs/",
                                   "cluster/my_logs/a"}));
  EXPECT_THROW(OutputFolder(target, "run"), InputError);  // still not rowsim's to delete
  EXPECT_EQ(readFile(target / "cases" / "notes.txt"), "n");
  for (const std::string& s : strangers) fs::remove_all(target / s);
  EXPECT_NO_THROW(OutputFolder(target, "run"));  // once they are moved away
  EXPECT_EQ(readFile(target / "plots" / "bode.png"), "png");
}

// A case still running (its staging folder, with its proof) is the task's.
TEST_F(OutputFolderTest, ACasesStagingFolderInAnOpenFolderIsTheTasks) {
  const fs::path target = dir_ / "sweep";
  {
    OutputFolder out(target, "sweep");
    fs::create_directories(out.staging() / "cases");
    out.commit(kOpen);
  }
  OutputFolder running(target / "cases" / "000", "run");
  writeFile(running.staging() / "trace.csv", "t_s");
  EXPECT_NO_THROW(OutputFolder(target, "sweep"));
  fs::create_directories(target / "cases" / ".000.partial-fake");  // no proof
  EXPECT_THROW(OutputFolder(target, "sweep"), InputError);
}

}  // namespace
}  // namespace rowsim::app
