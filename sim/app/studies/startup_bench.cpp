#include "sim/app/studies/startup_bench.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/app/engines/case_runner.hpp"
#include "sim/os/interrupt.hpp"
#include "sim/process/executable_search.hpp"

#ifndef ROWSIM_DATA_DIR
#error "ROWSIM_DATA_DIR must be defined by the build"
#endif

extern char** environ;

namespace rowsim::app {
namespace {

struct Timed {
  int exit_code = -1;  // the child's, or 128 + its signal
  double wall_s = 0;
};

// Runs argv with its output to /dev/null; its exit and wall time.
Timed timedRun(const std::vector<std::string>& args) {
  throwIfInterrupted();
  std::vector<char*> argv;
  std::vector<std::string> words = args;
  for (std::string& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  const auto start = std::chrono::steady_clock::now();
  pid_t pid = 0;
  const int spawned = posix_spawnp(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  Timed timed;
  if (spawned != 0) return timed;
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  timed.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  timed.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  throwIfInterrupted();
  return timed;
}

double bestWall_s(const std::vector<std::string>& args, int repeat) {
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i < repeat; ++i) {
    const Timed t = timedRun(args);
    if (t.exit_code != 0) throw std::runtime_error("bench --startup: " + args[0] + " failed");
    best = std::min(best, t.wall_s);
  }
  return best;
}

double loopOf(const std::filesystem::path& summary) {
  std::ifstream in(summary);
  return nlohmann::json::parse(in).at("metrics").at("wall_time_s").get<double>();
}

// The sum of the step loops of every run under `folder` [s].
double loopsUnder(const std::filesystem::path& folder) {
  double sum = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(folder)) {
    if (entry.path().filename() == "summary.json") sum += loopOf(entry.path());
  }
  return sum;
}

// A folder of its own under the system's temporary folder, removed at the end.
class Scratch {
 public:
  Scratch() {
    std::string pattern = (std::filesystem::temp_directory_path() / "rowsim-bench-XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr)
      throw std::runtime_error("cannot make a temporary folder");
    path_ = pattern;
  }
  ~Scratch() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

void row(const std::string& what, const std::string& measured, const std::string& goal) {
  std::cout << "| " << what << " | " << measured << " | " << goal << " |\n";
}

std::string ms(double s) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f ms", 1e3 * s);
  return text;
}

std::string ratio(double process_s, double bound_s) {
  char text[96];
  std::snprintf(text, sizeof text, "%.2f s against %.2f s: %.2fx", process_s, bound_s,
                process_s / bound_s);
  return text;
}

// Whether `tool args... rowsim keys` runs (exit 0), or that the tool is missing.
std::string underTool(const std::string& tool, std::vector<std::string> args,
                      const std::string& rowsim) {
#ifdef ROWSIM_SANITIZED
  // valgrind cannot run a sanitizer build, nor LeakSanitizer under gdb.
  return "not measured in a sanitizer build";
#endif
  if (!findExecutable(tool)) return tool + " is not installed";
  args.insert(args.begin(), tool);
  args.push_back(rowsim);
  args.push_back("keys");
  return timedRun(args).exit_code == 0 ? "runs" : "FAILS";
}

}  // namespace

void benchStartup(int repeat, bool studies, int sweep_cases) {
  const std::string rowsim = selfExecutable().string();
  const std::string data = ROWSIM_DATA_DIR;
  const int starts = std::max(repeat, 10);
  Scratch scratch;
  std::cout << "| what | measured (best of " << repeat << "; starts best of " << starts
            << ") | goal (issue 28) |\n| --- | --- | --- |\n";
  row("`rowsim keys`", ms(bestWall_s({rowsim, "keys"}, starts)), "<= 20 ms");
  row("`rowsim --version`", ms(bestWall_s({rowsim, "--version"}, starts)), "");

  // The short run: its process against its own step loop.
  double best_process = std::numeric_limits<double>::infinity();
  double its_loop = 0;
  for (int i = 0; i < repeat; ++i) {
    const std::filesystem::path out = scratch.path() / ("run" + std::to_string(i));
    const Timed t = timedRun({rowsim, "run", data + "/scenarios/field/soybean_0.5.yaml", "--quiet",
                              "--no-report", "--threads", "1", "--out", out.string()});
    if (t.exit_code > 1) throw std::runtime_error("bench --startup: the soybean run failed");
    if (t.wall_s < best_process) {
      best_process = t.wall_s;
      its_loop = loopOf(out / "summary.json");
    }
  }
  row("soybean 0.5 m/s run (`--threads 1 --quiet --no-report`): process against its step loop",
      ratio(best_process, its_loop), "<= 1.3x");
  row("`valgrind --tool=none rowsim keys`", underTool("valgrind", {"-q", "--tool=none"}, rowsim),
      "runs");
  row("`gdb -batch -ex run rowsim keys`",
      underTool("gdb", {"-batch", "-return-child-result", "-ex", "run", "--args"}, rowsim), "runs");
  if (!studies) return;

  const std::filesystem::path validate = scratch.path() / "validate";
  const Timed v = timedRun(
      {rowsim, "validate", "--seeds", "10", "-j", "2", "--quiet", "--out", validate.string()});
  if (v.exit_code > 1) throw std::runtime_error("bench --startup: validate failed");
  row("`rowsim validate --seeds 10 -j 2`: wall against the sum of its step loops / 2",
      ratio(v.wall_s, loopsUnder(validate / "runs") / 2.0), "<= 1.3x");

  const std::filesystem::path sweep_file = scratch.path() / "seeds.yaml";
  {
    std::ofstream f(sweep_file);
    f << "name: startup_seeds\nbase: " << data << "/scenarios/field/soybean_1.0.yaml\ngrid:\n"
      << "  sim.seed: [";
    for (int i = 1; i <= sweep_cases; ++i) f << (i > 1 ? ", " : "") << i;
    f << "]\n";
  }
  const std::filesystem::path sweep = scratch.path() / "sweep";
  const Timed w = timedRun({rowsim, "sweep", sweep_file.string(), "-j", "2", "--quiet",
                            "--max-cases", std::to_string(sweep_cases), "--out", sweep.string()});
  if (w.exit_code > 1) throw std::runtime_error("bench --startup: the sweep failed");
  row("sweep of " + std::to_string(sweep_cases) +
          " seeds of the 20 m soybean 1.0 m/s run, `-j 2`: wall against the sum of its step "
          "loops / 2",
      ratio(w.wall_s, loopsUnder(sweep / "cases") / 2.0), "<= 1.3x");
}

}  // namespace rowsim::app
