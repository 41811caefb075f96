// rowsim never loses a user's work: an output path is replaced only when it
// is a complete rowsim output; SIGINT/SIGTERM and crashes leave nothing that
// looks complete, and the next run clears what a killed one left; a
// controller plugin that returns NaN, calls exit() or crashes cannot make a
// run look successful.

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "run_helpers.hpp"

namespace rowsim::test {
namespace {

namespace fs = std::filesystem;

const std::string kShortRun = "run --set tractor.run_length_m=4 --quiet --no-report";
// Long enough (several seconds of wall time) to be interrupted half-way.
const std::vector<std::string> kLongRun{
    "run",     "--set",      "tractor.run_length_m=120", "--set", "field.length_m=130",
    "--quiet", "--no-report"};

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// Entries whose name holds ".partial-" anywhere below `dir`.
std::vector<fs::path> partialsBelow(const fs::path& dir) {
  std::vector<fs::path> found;
  if (!fs::exists(dir)) return found;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (contains(e.path().filename().string(), ".partial-")) found.push_back(e.path());
  }
  return found;
}

// `NAME/out` in a fresh folder of this test's own, so that the partial
// folders of tests running beside it are never seen.
fs::path scratch(const std::string& name) {
  const fs::path root = freshDir(name);
  fs::create_directories(root);
  return root / "out";
}

// A rowsim process started in the background, its output into a log file.
struct Background {
  pid_t pid = -1;
  fs::path log;
};

Background spawnRowsim(const std::vector<std::string>& arguments, const fs::path& log) {
  std::vector<std::string> args{ROWSIM_EXE};
  args.insert(args.end(), arguments.begin(), arguments.end());
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  Background b;
  b.log = log;
  b.pid = ::fork();
  if (b.pid == 0) {
    // Whatever started the tests (nohup, a CI runner) may ignore hang-ups;
    // rowsim keeps an ignored SIGHUP ignored, and the tests send it one.
    ::signal(SIGHUP, SIG_DFL);
    std::FILE* out = std::fopen(log.c_str(), "w");
    if (out != nullptr) {
      ::dup2(::fileno(out), STDOUT_FILENO);
      ::dup2(::fileno(out), STDERR_FILENO);
    }
    ::execv(argv[0], argv.data());
    _exit(127);
  }
  return b;
}

// Waits at most `limit` for the process; returns its wait status, or kills
// it and fails the test when it does not end.
int waitFor(const Background& b, std::chrono::seconds limit) {
  const auto deadline = std::chrono::steady_clock::now() + limit;
  int status = 0;
  while (::waitpid(b.pid, &status, WNOHANG) == 0) {
    if (std::chrono::steady_clock::now() > deadline) {
      ::kill(b.pid, SIGKILL);
      ::waitpid(b.pid, &status, 0);
      ADD_FAILURE() << "rowsim did not end within " << limit.count() << " s";
      return -1;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return status;
}

// Waits until `predicate` holds (at most 60 s: the machine may be busy).
template <typename Predicate>
bool waitUntil(Predicate predicate) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!predicate()) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return true;
}

// True when process `pid` has a handler installed for `signal_number`
// (its SigCgt mask in /proc/PID/status).
bool catchesSignal(pid_t pid, int signal_number) {
  std::ifstream status("/proc/" + std::to_string(pid) + "/status");
  for (std::string line; std::getline(status, line);) {
    if (line.rfind("SigCgt:", 0) == 0) {
      const unsigned long long mask = std::stoull(line.substr(7), nullptr, 16);
      return (mask >> (signal_number - 1) & 1ULL) != 0;
    }
  }
  return false;
}

// True when some live process's command line mentions `text`.
bool aProcessMentions(const std::string& text) {
  for (const auto& e : fs::directory_iterator("/proc")) {
    const std::string name = e.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::string cmdline = readFile(e.path() / "cmdline");
    for (char& c : cmdline) c = c == '\0' ? ' ' : c;
    if (contains(cmdline, text) && std::stoi(name) != ::getpid()) return true;
  }
  return false;
}

TEST(OutputSafety, AFolderOfTheUsersIsRefusedAndKept) {
  const fs::path data = scratch("safety_user_folder");
  fs::create_directories(data);
  std::ofstream(data / "thesis.tex") << "x";
  const CommandResult r = runRowsim(kShortRun + " --out " + data.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(contains(r.output, data.string())) << r.output;
  EXPECT_TRUE(contains(r.output, "not a complete rowsim output folder")) << r.output;
  EXPECT_EQ(readFile(data / "thesis.tex"), "x");
  EXPECT_EQ(std::distance(fs::directory_iterator(data), fs::directory_iterator()), 1);
}

TEST(OutputSafety, TheCurrentFolderIsRefused) {
  const fs::path here = scratch("safety_dot");
  fs::create_directories(here);
  fs::copy_file(fs::path(ROWSIM_SOURCE_DIR) / "scenarios/field/soybean_1.0.yaml", here / "s.yaml");
  const CommandResult r =
      runRowsim("run " + (here / "s.yaml").string() +
                " --set tractor.run_length_m=4 --quiet --no-report --out " + here.string() + "/.");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(fs::exists(here / "s.yaml"));
}

TEST(OutputSafety, AFileALinkAndADeviceAreRefused) {
  const fs::path dir = scratch("safety_not_folders");
  fs::create_directories(dir);
  std::ofstream(dir / "afile.txt") << "keep";
  CommandResult r = runRowsim(kShortRun + " --out " + (dir / "afile.txt").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_EQ(readFile(dir / "afile.txt"), "keep");

  ASSERT_EQ(runRowsim(kShortRun + " --out " + (dir / "real").string()).exit_code, 0);
  fs::create_directory_symlink(dir / "real", dir / "link");
  r = runRowsim(kShortRun + " --out " + (dir / "link").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(contains(r.output, "symbolic link")) << r.output;
  EXPECT_TRUE(fs::is_symlink(dir / "link"));

  r = runRowsim(kShortRun + " --out /dev/null");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
}

TEST(OutputSafety, AnOlderRowsimOutputIsReplaced) {
  const fs::path out = scratch("safety_rerun");
  ASSERT_EQ(runRowsim(kShortRun + " --seed 3 --out " + out.string()).exit_code, 0);
  const std::string first = readFile(out / "trace.csv");
  const CommandResult r = runRowsim(kShortRun + " --seed 4 --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(readFile(out / "trace.csv"), first);
  EXPECT_TRUE(partialsBelow(out.parent_path()).empty());
}

void expectInterruptedRunLeavesNothing(int signal_number, int exit_code, const std::string& name) {
  const fs::path out = scratch(name);
  std::vector<std::string> args = kLongRun;
  args.insert(args.end(), {"--out", out.string()});
  const Background b = spawnRowsim(args, out.string() + ".log");
  ASSERT_TRUE(waitUntil([&] { return !partialsBelow(out.parent_path()).empty(); }));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  ::kill(b.pid, signal_number);
  const int status = waitFor(b, std::chrono::seconds(60));
  const std::string log = readFile(b.log);
  ASSERT_TRUE(WIFEXITED(status)) << log;
  EXPECT_EQ(WEXITSTATUS(status), exit_code) << log;
  EXPECT_TRUE(contains(log, "interrupted by")) << log;
  EXPECT_FALSE(fs::exists(out));
  EXPECT_TRUE(partialsBelow(out.parent_path()).empty());
}

TEST(OutputSafety, SigintStopsARunAndRemovesItsPartialFolder) {
  expectInterruptedRunLeavesNothing(SIGINT, 130, "safety_sigint");
}

TEST(OutputSafety, SigtermStopsARunAndRemovesItsPartialFolder) {
  expectInterruptedRunLeavesNothing(SIGTERM, 143, "safety_sigterm");
}

// SIGKILL of rowsim left an exec: controller that hangs running, orphaned:
// it now dies with rowsim (PR_SET_PDEATHSIG).
TEST(OutputSafety, AControllerChildDiesWithAKilledRowsim) {
  const fs::path out = scratch("safety_pdeathsig");
  const std::string marker = "987.125";  // names the child in /proc
  const Background b =
      spawnRowsim({"run", "--set", "tractor.run_length_m=4", "--quiet", "--no-report",
                   "--controller", "exec:sleep " + marker, "--out", out.string()},
                  out.string() + ".log");
  // The controller itself: a process whose command line is `sleep MARKER`
  // (rowsim's own mentions `exec:sleep MARKER`).
  const auto controllerRuns = [&marker] {
    for (const auto& e : fs::directory_iterator("/proc")) {
      if (readFile(e.path() / "cmdline") == "sleep" + std::string(1, '\0') + marker + '\0') {
        return true;
      }
    }
    return false;
  };
  ASSERT_TRUE(waitUntil(controllerRuns));
  ::kill(b.pid, SIGKILL);
  waitFor(b, std::chrono::seconds(60));
  EXPECT_TRUE(waitUntil([&] { return !controllerRuns(); })) << "the controller outlived rowsim";
}

// SIGINT while a large surveyed field loads was honoured only after the
// reader, the plant generator and the tile's meshes were done (7.5 s for
// 20,000 plants, minutes for 900,000). Each loop now looks at the signal:
// 200,000 plants on 20 m take several seconds to set up, and SIGINT at any
// point of it, 0.3 to 3 s after rowsim began to catch it, ends rowsim within
// the bound (measured 0.02-0.08 s; the 2 s leave room for a sanitizer build
// on a busy machine).
TEST(OutputSafety, SigintDuringALargeSurveyedFieldsSetUpIsHonouredAtOnce) {
  const fs::path dir = scratch("safety_sigint_setup").parent_path();
  {
    std::ofstream plants(dir / "plants.csv");
    plants << "x_m,y_m\n";
    for (int i = 0; i < 200000; ++i) plants << i * 1e-4 << "," << (i % 7) * 1e-3 << "\n";
  }
  std::ofstream(dir / "s.yaml") << "name: big_survey\nsim: {type: field}\n"
                                   "field: {target: row, plants_csv: plants.csv, length_m: 30}\n"
                                   "tractor: {speed_m_s: 1.0, run_length_m: 20}\n";
  for (const int after_ms : {300, 1500, 3000}) {
    const fs::path out = dir / ("out" + std::to_string(after_ms));
    const Background b = spawnRowsim({"run", (dir / "s.yaml").string(), "--quiet", "--no-report",
                                      "--threads", "1", "--out", out.string()},
                                     out.string() + ".log");
    // Counted from when rowsim catches SIGINT (before that, as for any
    // program, the signal's default action ends it: a sanitizer build takes
    // a few hundred milliseconds to get there).
    ASSERT_TRUE(waitUntil([&] { return catchesSignal(b.pid, SIGINT); }));
    std::this_thread::sleep_for(std::chrono::milliseconds(after_ms));
    const auto sent = std::chrono::steady_clock::now();
    ::kill(b.pid, SIGINT);
    const int status = waitFor(b, std::chrono::seconds(60));
    const double took_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - sent).count();
    const std::string log = readFile(b.log);
    ASSERT_TRUE(WIFEXITED(status)) << log;
    EXPECT_EQ(WEXITSTATUS(status), 130) << "SIGINT after " << after_ms << " ms: " << log;
    EXPECT_LT(took_s, 2.0) << "SIGINT after " << after_ms << " ms: " << log;
    EXPECT_FALSE(fs::exists(out));
    std::printf("SIGINT %d ms into the set-up: rowsim ended %.3f s later\n", after_ms, took_s);
  }
  EXPECT_TRUE(partialsBelow(dir).empty());
}

// A closed terminal or ssh session: as SIGTERM, with SIGHUP's own code.
TEST(OutputSafety, SighupStopsARunAndRemovesItsPartialFolder) {
  expectInterruptedRunLeavesNothing(SIGHUP, 129, "safety_sighup");
}

void expectInterruptedSweepLeavesNothing(int signal_number, int exit_code,
                                         const std::string& name) {
  const fs::path out = scratch(name);
  const Background b =
      spawnRowsim({"sweep", std::string(SCENARIO_TEST_DIR) + "/reduced_frequency_response.yaml",
                   "-j", "2", "--quiet", "--out", out.string()},
                  out.string() + ".log");
  // Wait until a case is running inside the sweep's staging folder.
  ASSERT_TRUE(waitUntil([&] {
    for (const auto& p : partialsBelow(out.parent_path())) {
      if (p.parent_path().filename() == "cases") return true;
    }
    return false;
  }));
  ::kill(b.pid, signal_number);
  const int status = waitFor(b, std::chrono::seconds(60));
  const std::string log = readFile(b.log);
  ASSERT_TRUE(WIFEXITED(status)) << log;
  EXPECT_EQ(WEXITSTATUS(status), exit_code) << log;
  EXPECT_FALSE(fs::exists(out));
  EXPECT_TRUE(partialsBelow(out.parent_path()).empty());
  EXPECT_FALSE(aProcessMentions(out.string())) << "a case outlived its sweep";
}

TEST(OutputSafety, SigtermStopsASweepAndItsCases) {
  expectInterruptedSweepLeavesNothing(SIGTERM, 143, "safety_sweep_sigterm");
}

// A closed terminal used to leave a sweep's cases running, orphaned.
TEST(OutputSafety, SighupStopsASweepAndItsCases) {
  expectInterruptedSweepLeavesNothing(SIGHUP, 129, "safety_sweep_sighup");
}

TEST(OutputSafety, AKilledRunNeverLooksCompleteAndTheNextRunClearsIt) {
  const fs::path out = scratch("safety_sigkill");
  std::vector<std::string> args = kLongRun;
  args.insert(args.end(), {"--out", out.string()});
  const Background b = spawnRowsim(args, out.string() + ".log");
  // Killed once its staging folder carries the proof that it is rowsim's.
  ASSERT_TRUE(waitUntil([&] {
    for (const auto& p : partialsBelow(out.parent_path())) {
      if (fs::exists(p / ".rowsim-staging.json")) return true;
    }
    return false;
  }));
  ::kill(b.pid, SIGKILL);
  waitFor(b, std::chrono::seconds(60));
  EXPECT_FALSE(fs::exists(out));
  EXPECT_FALSE(partialsBelow(out.parent_path()).empty());  // SIGKILL cannot clean up...
  const CommandResult r = runRowsim(kShortRun + " --out " + out.string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(partialsBelow(out.parent_path()).empty());  // ...the next run does
}

// `mkdir .out.partial-HOST.424242` by hand: named like a dead run's staging
// folder, but without rowsim's proof, so the next run leaves it alone.
TEST(OutputSafety, AFolderNamedLikeADeadRunsStagingFolderIsKept) {
  const fs::path out = scratch("safety_named_like_staging");
  char host[256] = {0};
  ::gethostname(host, sizeof host - 1);
  const pid_t dead = ::fork();
  if (dead == 0) _exit(0);
  ::waitpid(dead, nullptr, 0);
  const fs::path users =
      out.parent_path() / (".out.partial-" + std::string(host) + "." + std::to_string(dead));
  fs::create_directories(users);
  std::ofstream(users / "f") << "d";
  const fs::path huge =
      out.parent_path() / (".out.partial-" + std::string(host) + ".99999999999999999999");
  fs::create_directories(huge);
  const CommandResult r = runRowsim(kShortRun + " --out " + out.string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(readFile(users / "f"), "d");
  EXPECT_TRUE(fs::is_directory(huge));
}

TEST(OutputSafety, AFailedRunLeavesNoParentFoldersItMade) {
  const fs::path root = scratch("safety_failed_parents").parent_path();
  const CommandResult r = runRowsim(kShortRun + " --controller " FAULT_PLUGIN_NAN " --out " +
                                    (root / "new" / "a" / "o").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_FALSE(fs::exists(root / "new")) << r.output;
}

TEST(PluginFaults, ANonFiniteVoltageIsExitTwoNamingThePlugin) {
  const fs::path out = scratch("safety_nan_plugin");
  const CommandResult r =
      runRowsim(kShortRun + " --controller " FAULT_PLUGIN_NAN " --out " + out.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(contains(r.output, FAULT_PLUGIN_NAN)) << r.output;
  EXPECT_TRUE(contains(r.output, "non-finite voltage_v")) << r.output;
  EXPECT_TRUE(contains(r.output, "at face 3, t = ")) << r.output;
  EXPECT_FALSE(fs::exists(out));
}

TEST(PluginFaults, ExitInsideAPluginIsNeverSuccess) {
  const fs::path out = scratch("safety_exit_plugin");
  const CommandResult r =
      runRowsim(kShortRun + " --controller " FAULT_PLUGIN_EXIT " --out " + out.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(contains(r.output, "exit() was called inside controller " FAULT_PLUGIN_EXIT))
      << r.output;
  EXPECT_FALSE(fs::exists(out));
}

TEST(PluginFaults, ACrashInsideAPluginNamesItAndLeavesNothingComplete) {
  const fs::path out = scratch("safety_crash_plugin");
  const Background b =
      spawnRowsim({"run", "--set", "tractor.run_length_m=4", "--quiet", "--no-report",
                   "--controller", FAULT_PLUGIN_CRASH, "--out", out.string()},
                  out.string() + ".log");
  const int status = waitFor(b, std::chrono::seconds(60));
  const std::string log = readFile(b.log);
#if defined(ROWSIM_SANITIZED)
  // AddressSanitizer reports the crash itself, with the plugin in its stack.
  EXPECT_TRUE(contains(log, "SEGV")) << log;
  EXPECT_NE(status, 0);
#else
  // The run's process died by the signal; rowsim, watching it, exits 2.
  ASSERT_TRUE(WIFEXITED(status)) << log;
  EXPECT_EQ(WEXITSTATUS(status), 2) << log;
  EXPECT_TRUE(contains(log, "crashed with SIGSEGV inside controller " FAULT_PLUGIN_CRASH)) << log;
#endif
  EXPECT_FALSE(fs::exists(out));
  // What the crash left behind is cleared by the next run to the same place.
  ASSERT_EQ(runRowsim(kShortRun + " --out " + out.string()).exit_code, 0);
  EXPECT_TRUE(partialsBelow(out.parent_path()).empty());
}

// `_exit(0)` in rg_step or rg_create ended rowsim with exit 0 and no
// results: a CI gate passed.
TEST(PluginFaults, QuickExitInsideAPluginIsExitTwoNamingIt) {
  for (const char* plugin : {FAULT_PLUGIN_QUICK_EXIT, FAULT_PLUGIN_CREATE_EXIT}) {
    const fs::path out =
        scratch(std::string("safety_quick_exit_") + fs::path(plugin).stem().string());
    const CommandResult r =
        runRowsim(kShortRun + " --controller " + plugin + " --out " + out.string());
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_TRUE(contains(r.output, std::string("controller ") + plugin)) << r.output;
    EXPECT_TRUE(contains(r.output, "before its results were written")) << r.output;
    EXPECT_FALSE(fs::exists(out));
    EXPECT_TRUE(partialsBelow(out.parent_path()).empty());
  }
}

// A crash in rg_destroy, after the results were committed, said no results
// were written and exited 139 with the output complete.
TEST(PluginFaults, ACrashAfterTheResultsKeepsThemAndSaysSo) {
  const fs::path out = scratch("safety_destroy_crash");
  const CommandResult r =
      runRowsim(kShortRun + " --controller " FAULT_PLUGIN_DESTROY_CRASH " --out " + out.string());
  // (Under AddressSanitizer too: it reports the crash, rowsim's watcher decides.)
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "after its results were complete")) << r.output;
  EXPECT_FALSE(contains(r.output, "no results were written")) << r.output;
  EXPECT_TRUE(fs::exists(out / "summary.json"));
}

// A sweep's case that crashes costs that case alone, whether its cases
// start as forked copies of the sweep (the default) or exec rowsim: the
// other case completes, the crashed one is reported with its message, and
// the sweep ends with exit 2.
TEST(SweepSafety, ACrashingCaseCostsThatCaseAloneForkedOrExeced) {
  for (const char* start : {"fork", "exec"}) {
    const fs::path out = scratch(std::string("sweep_crashing_case_") + start);
    const fs::path dir = out.parent_path();
    std::ofstream(dir / "sweep.yaml")
        << "name: crashing_case\nbase: " << ROWSIM_SOURCE_DIR
        << "/scenarios/indoor/step_base.yaml\nset:\n  rig.duration_s: 1.5\n"
           "grid:\n  controller.library: [\"\", \"" FAULT_PLUGIN_CRASH "\"]\n";
    ::setenv("ROWSIM_CASE_START", start, 1);
    const CommandResult r =
        runRowsim("sweep " + (dir / "sweep.yaml").string() + " -j 2 --quiet --out " + out.string());
    ::unsetenv("ROWSIM_CASE_START");
    EXPECT_EQ(r.exit_code, 2) << start << ": " << r.output;
    const nlohmann::json cases = readJson(out / "sweep.json")["cases"];
    ASSERT_EQ(cases.size(), 2u) << start;
    EXPECT_EQ(cases[0]["exit_code"], 0) << start;
    EXPECT_TRUE(fs::exists(out / "cases" / "000" / "summary.json")) << start;
    EXPECT_EQ(cases[1]["exit_code"], 2) << start;
#if !defined(ROWSIM_SANITIZED)
    EXPECT_TRUE(contains(cases[1]["error"].get<std::string>(),
                         "crashed with SIGSEGV inside controller " FAULT_PLUGIN_CRASH))
        << start << ": " << cases[1].dump();
#endif
    EXPECT_FALSE(fs::exists(out / "cases" / "001" / "summary.json")) << start;
  }
}

// A sweep's cases each read the base scenario when they started: editing
// it mid-sweep gave cases 0-1 one rig and cases 2-3 another, exit 0. The
// sweep reads it once (DIR/scenario/NAME.yaml) and every case runs that.
TEST(SweepSafety, EditingTheBaseScenarioMidSweepChangesNoCase) {
  const fs::path out = scratch("sweep_base_edit");
  const fs::path dir = out.parent_path();
  fs::copy_file(fs::path(ROWSIM_SOURCE_DIR) / "scenarios/indoor/crank_base.yaml",
                dir / "base.yaml");
  std::ofstream(dir / "sweep.yaml") << "name: base_edit\nbase: base.yaml\nset:\n  rig.cycles: 2\n"
                                       "grid:\n  rig.frequency_hz: [0.2, 0.25, 0.3, 0.33]\n";
  const Background b = spawnRowsim(
      {"sweep", (dir / "sweep.yaml").string(), "-j", "1", "--quiet", "--out", out.string()},
      out.string() + ".log");
  // Once the first case has finished, the base changes under the sweep.
  ASSERT_TRUE(waitUntil([&] {
    for (const auto& p : partialsBelow(dir)) {
      if (fs::exists(p / "cases" / "000" / "summary.json")) return true;
    }
    return false;
  }));
  std::string base = readFile(dir / "base.yaml");
  const std::string from = "crank_amplitude_mm: 75";
  ASSERT_NE(base.find(from), std::string::npos);
  base.replace(base.find(from), from.size(), "crank_amplitude_mm: 40");
  std::ofstream(dir / "base.yaml") << base;
  const int status = waitFor(b, std::chrono::seconds(120));
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << readFile(b.log);
  for (const char* c : {"000", "001", "002", "003"}) {
    const std::string summary = readFile(out / "cases" / c / "summary.json");
    EXPECT_NE(summary.find("\"crank_amplitude_mm\": 75.0"), std::string::npos) << c;
    EXPECT_NE(summary.find((dir / "base.yaml").string()), std::string::npos)
        << c;  // named after it
  }
  EXPECT_NE(readFile(out / "scenario" / "base.yaml").find(from), std::string::npos);
}

}  // namespace
}  // namespace rowsim::test
