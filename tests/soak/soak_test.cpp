// Soak test: the longest field run today's key ranges allow, through the real
// `rowsim run`, watched from outside. rowsim's stderr is a pseudo-terminal,
// so it draws its progress line ("NN%  t = T s": percent of run-up plus run,
// simulated time, at most five times a second); the test reads each line as
// it arrives and samples the process's resident memory and CPU time from
// /proc. The run's first and last fifth must cost the same per metre and
// hold the same peak memory: a leak or a cost that grows with the distance
// travelled shows as a difference.

#include <gtest/gtest.h>
#include <poll.h>
#include <pty.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#ifndef ROWSIM_EXE
#error "ROWSIM_EXE must name the rowsim executable"
#endif

namespace {

// The slowest travel (sim/scenario/schema.cpp: speed >= 0.1 m/s) over a
// 150 m run: 1,500 s of simulated time, the most physics steps and laser
// rays a run of a thesis field's length takes (the schema allows runs up to
// 4990 m; "Fields of any length" in docs/performance.md measures those; the
// field needs run-up 3 m + run + 4 m). trace.csv is thinned
// to 10 Hz so that the rows that legitimately grow with the run (trace,
// faces, stations: about 2.6 MB in all) stay near 1 % of the memory.
constexpr double kSpeed_m_s = 0.1;
const std::vector<std::string> kOverrides = {"field.length_m=160", "tractor.run_length_m=150",
                                             "tractor.speed_m_s=0.1", "field.target=row",
                                             "sim.trace_rate_hz=10"};
// What the progress percent counts: the default run-up of 3 m plus the run.
constexpr double kTravel_m = 3 + 150;

// The fifths compared, in percent as the progress line shows it: 19 points
// each, leaving out the first percent (the first redraw comes 0.2 s into the
// loop) and the last two (the run may end before a redraw shows them).
constexpr int kFirstFifth[2] = {1, 20};
constexpr int kLastFifth[2] = {79, 98};

// Peak memory of the last fifth at most this much above the first's: the
// terrain, plants and Bullet world are built before the loop and only the
// recorded rows grow, so 10 % leaves room for the allocator yet catches a
// leak of 20 bytes per physics step (1.2 million steps lie between).
constexpr double kRssTolerance = 0.10;

// Cost per metre: the distance is the simulated time times the speed (the
// progress line's 0.1 s is 1 cm), the cost the CPU time between two progress
// lines. Other processes on a shared machine only ever slow a stretch down
// (a busy sibling hyperthread costs rowsim 40 %), so each fifth counts its
// fastest of five stretches (6 m, about 2 s each), and the two must agree
// within 25 %. CPU rather than wall time, which also holds the time rowsim
// waited for a core; wall time is reported.
constexpr int kStretchesPerFifth = 5;
constexpr double kCostPerMetreTolerance = 0.25;

// One progress line, as it arrived.
struct ProgressLine {
  double wall_s;  // since the fork
  double cpu_s;   // user + system CPU time of the run
  int percent;
  double sim_time_s;
};

// One sample of the process's memory.
struct MemorySample {
  long rss_kb;  // VmRSS
  int percent;  // of the latest progress line; -1 before the first
};

long residentKilobytes(pid_t pid) {
  std::ifstream status("/proc/" + std::to_string(pid) + "/status");
  for (std::string line; std::getline(status, line);) {
    if (line.rfind("VmRSS:", 0) == 0) return std::stol(line.substr(6));
  }
  return -1;  // the process has just ended
}

double cpuSeconds(pid_t pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string text;
  std::getline(stat, text);
  // Fields after the command name (which may hold spaces) start at ')';
  // utime and stime are fields 14 and 15, i.e. the 12th and 13th after it.
  std::istringstream after(text.substr(text.rfind(')') + 2));
  std::string field;
  for (int i = 0; i < 11; ++i) after >> field;
  long utime = 0, stime = 0;
  after >> utime >> stime;
  return static_cast<double>(utime + stime) / static_cast<double>(::sysconf(_SC_CLK_TCK));
}

struct WatchedRun {
  std::vector<ProgressLine> lines;
  std::vector<MemorySample> memory;
  std::string terminal;  // everything rowsim wrote
  int exit_status = -1;
};

// Runs rowsim with its terminal on a pseudo-terminal: every progress line is
// timed when it arrives, and the memory is sampled every 50 ms.
WatchedRun watchRun(const std::vector<std::string>& arguments) {
  int terminal = -1;
  const auto start = std::chrono::steady_clock::now();
  const pid_t pid = ::forkpty(&terminal, nullptr, nullptr, nullptr);
  if (pid < 0) throw std::runtime_error("forkpty failed");
  if (pid == 0) {
    std::vector<char*> argv;
    for (const std::string& a : arguments) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(argv[0], argv.data());
    std::perror("execv");
    ::_exit(127);
  }
  WatchedRun run;
  // Up to the simulated time: rowsim writes each line with one fprintf and
  // a flush; what may follow (", 2 min 05 s left") is not needed.
  const std::regex progress(R"((\d+)%  t = ([0-9.]+) s(\s|$))");
  std::string line;  // since the last carriage return
  for (bool open = true; open;) {
    pollfd ready{terminal, POLLIN, 0};
    if (::poll(&ready, 1, 50) > 0) {
      char buffer[4096];
      const ssize_t got = ::read(terminal, buffer, sizeof buffer);
      open = got > 0;  // EIO once rowsim has closed the terminal
      for (ssize_t i = 0; i < got; ++i) {
        run.terminal += buffer[i];
        if (buffer[i] == '\r' || buffer[i] == '\n') {
          line.clear();
        } else {
          line += buffer[i];
        }
      }
      std::smatch match;
      if (std::regex_search(line, match, progress)) {
        const double wall_s =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        run.lines.push_back({wall_s, cpuSeconds(pid), std::stoi(match[1]), std::stod(match[2])});
        line.clear();
      }
    }
    const long rss_kb = residentKilobytes(pid);
    const int percent = run.lines.empty() ? -1 : run.lines.back().percent;
    if (rss_kb > 0) run.memory.push_back({rss_kb, percent});
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  ::close(terminal);
  run.exit_status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return run;
}

struct Fifth {
  double metres = 0;
  double cpu_s_per_m = 0;   // of its fastest stretch
  double wall_s_per_m = 0;  // of its fastest stretch
  long peak_rss_kb = 0;
};

using LineIterator = std::vector<ProgressLine>::const_iterator;

// The first line at or after simulated time t_s (the last line if none).
LineIterator lineAt(const std::vector<ProgressLine>& lines, double t_s) {
  const auto found = std::find_if(lines.begin(), lines.end(),
                                  [&](const ProgressLine& l) { return l.sim_time_s >= t_s; });
  return found == lines.end() ? lines.end() - 1 : found;
}

Fifth measure(const WatchedRun& run, const int (&range)[2]) {
  const auto reaches = [](int percent) {
    return [percent](const auto& sample) { return sample.percent >= percent; };
  };
  const auto first = std::find_if(run.lines.begin(), run.lines.end(), reaches(range[0]));
  const auto last = std::find_if(first, run.lines.end(), reaches(range[1]));
  if (last == run.lines.end()) throw std::runtime_error("the progress never reached the fifth");
  Fifth fifth;
  fifth.metres = kSpeed_m_s * (last->sim_time_s - first->sim_time_s);
  fifth.cpu_s_per_m = fifth.wall_s_per_m = 1e9;
  const double stretch_s = (last->sim_time_s - first->sim_time_s) / kStretchesPerFifth;
  for (int i = 0; i < kStretchesPerFifth; ++i) {
    const LineIterator from = lineAt(run.lines, first->sim_time_s + i * stretch_s);
    const LineIterator to = lineAt(run.lines, first->sim_time_s + (i + 1) * stretch_s);
    const double metres = kSpeed_m_s * (to->sim_time_s - from->sim_time_s);
    fifth.cpu_s_per_m = std::min(fifth.cpu_s_per_m, (to->cpu_s - from->cpu_s) / metres);
    fifth.wall_s_per_m = std::min(fifth.wall_s_per_m, (to->wall_s - from->wall_s) / metres);
  }
  const auto memory_from = std::find_if(run.memory.begin(), run.memory.end(), reaches(range[0]));
  const auto memory_to = std::find_if(memory_from, run.memory.end(), reaches(range[1] + 1));
  for (auto m = memory_from; m != memory_to; ++m) {
    fifth.peak_rss_kb = std::max(fifth.peak_rss_kb, m->rss_kb);
  }
  return fifth;
}

std::string describe(const char* name, const Fifth& fifth) {
  char text[200];
  std::snprintf(text, sizeof text,
                "%s: %.1f m, peak RSS %.1f MiB, fastest stretch %.4f CPU s/m, %.4f wall s/m", name,
                fifth.metres, fifth.peak_rss_kb / 1024.0, fifth.cpu_s_per_m, fifth.wall_s_per_m);
  return text;
}

TEST(Soak, LongFieldRunKeepsMemoryAndCostPerMetreFlat) {
  const std::filesystem::path out =
      std::filesystem::temp_directory_path() / ("rowsim-soak-" + std::to_string(::getpid()));
  std::vector<std::string> arguments = {ROWSIM_EXE, "run", "--out", out.string(), "--no-report"};
  for (const std::string& set : kOverrides) {
    arguments.push_back("--set");
    arguments.push_back(set);
  }
  const WatchedRun run = watchRun(arguments);
  std::filesystem::remove_all(out);
  ASSERT_EQ(run.exit_status, 0) << run.terminal;
  ASSERT_GE(run.lines.size(), 2u) << "no progress lines: " << run.terminal;
  // The distance from simulated time is the one the progress percent counts
  // (to its 1 % resolution): the tractor holds its speed.
  const ProgressLine& start = run.lines.front();
  const ProgressLine& end = run.lines.back();
  ASSERT_NEAR(kSpeed_m_s * (end.sim_time_s - start.sim_time_s),
              (end.percent - start.percent) * 0.01 * kTravel_m, 0.02 * kTravel_m);

  const Fifth first = measure(run, kFirstFifth);
  const Fifth last = measure(run, kLastFifth);
  std::cout << describe("first fifth", first) << "\n"
            << describe("last fifth ", last) << "\n"
            << "whole run: " << end.wall_s << " s wall, " << end.cpu_s << " s CPU, "
            << run.lines.size() << " progress lines\n";
  RecordProperty("first_fifth", describe("first fifth", first));
  RecordProperty("last_fifth", describe("last fifth", last));

  EXPECT_LE(last.peak_rss_kb, (1 + kRssTolerance) * first.peak_rss_kb);
  EXPECT_NEAR(last.cpu_s_per_m / first.cpu_s_per_m, 1.0, kCostPerMetreTolerance);
}

}  // namespace
