#include "sim/app/engines/slurm_engine.hpp"

#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <set>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include "sim/core/input_error.hpp"
#include "sim/os/interrupt.hpp"
#include "sim/os/interruptible_wait.hpp"
#include "sim/process/child_process.hpp"
#include "sim/process/executable_search.hpp"

namespace rowsim::app {
namespace {

namespace fs = std::filesystem;

// How often the wait asks squeue [s]: a case takes seconds to minutes.
constexpr auto kPollInterval = std::chrono::seconds(2);

struct ToolOutput {
  ExitStatus status;
  std::string out;  // its stdout
  std::string err;  // the tail of its stderr
};

ToolOutput runTool(const std::vector<std::string>& argv) {
  ChildProcess child(
      argv, ChildOutputs{ChildOutputs::Stdout::kPipe, ChildOutputs::Stderr::kKeepTail, ""});
  ToolOutput result;
  std::uint8_t buffer[4096];
  for (;;) {
    const ReadResult r = child.readSome(buffer, sizeof buffer,
                                        std::chrono::steady_clock::now() + std::chrono::minutes(1));
    if (r.status == StreamStatus::kClosed) break;
    if (r.status == StreamStatus::kTimedOut) {
      throw std::runtime_error(argv.front() + " gave no answer within a minute");
    }
    result.out.append(reinterpret_cast<const char*>(buffer), r.bytes);
  }
  result.status = child.waitForExit();
  result.err = child.stderrTail();
  return result;
}

// A word the shell takes as it is.
std::string shellQuoted(const std::string& word) {
  std::string quoted = "'";
  for (const char c : word) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

std::vector<std::string> commonOptions(const CasePlan& plan, const SlurmOptions& options,
                                       const std::string& name, const fs::path& log) {
  std::vector<std::string> argv{"sbatch",
                                "--parsable",
                                "--job-name=" + name,
                                "--output=" + log.string(),
                                "--chdir=" + plan.working_dir.string(),
                                "--ntasks=1",
                                "--cpus-per-task=1"};
  if (!options.partition.empty()) argv.push_back("--partition=" + options.partition);
  if (options.time_limit_min > 0)
    argv.push_back("--time=" + std::to_string(options.time_limit_min));
  return argv;
}

std::string submit(const std::vector<std::string>& argv) {
  const ToolOutput r = runTool(argv);
  if (r.status.signalled || r.status.code != 0) {
    throw std::runtime_error("sbatch refused the job (" + r.status.describe() + "): " + r.err);
  }
  // --parsable prints "JOBID" or "JOBID;CLUSTER".
  std::string id = r.out.substr(0, r.out.find_first_of(";\n"));
  if (id.empty() || id.find_first_not_of("0123456789") != std::string::npos) {
    throw std::runtime_error("sbatch printed no job id: '" + r.out + "'");
  }
  return id;
}

std::string joined(const std::vector<std::string>& words, const std::string& between) {
  std::string out;
  for (const std::string& w : words) out += (out.empty() ? "" : between) + w;
  return out;
}

// The array's index list: "0-9" for consecutive tasks, else "3,7,9".
std::string arraySpec(const std::vector<std::size_t>& tasks) {
  bool consecutive = true;
  for (std::size_t i = 1; i < tasks.size(); ++i) consecutive &= tasks[i] == tasks[i - 1] + 1;
  if (consecutive) return std::to_string(tasks.front()) + "-" + std::to_string(tasks.back());
  std::vector<std::string> words;
  for (const std::size_t t : tasks) words.push_back(std::to_string(t));
  return joined(words, ",");
}

void cancelJobs(const std::vector<std::string>& jobs) {
  std::vector<std::string> argv{"scancel"};
  argv.insert(argv.end(), jobs.begin(), jobs.end());
  try {
    runTool(argv);
  } catch (const std::exception&) {
    // Nothing more to do: the jobs end at their time limit.
  }
}

}  // namespace

void requireSlurmTools() {
  for (const char* tool : {"sbatch", "squeue", "scancel"}) {
    if (!findExecutable(tool)) {
      throw InputError(std::string("--engine slurm"),
                       std::string("needs Slurm's ") + tool +
                           " on PATH (Debian: slurm-client; .ci/slurm-up starts a cluster here)");
    }
  }
}

std::string submitTaskArray(const CasePlan& plan, const fs::path& dir,
                            const std::vector<std::size_t>& tasks, const SlurmOptions& options,
                            const std::string& name) {
  std::vector<std::size_t> all;
  for (std::size_t t = 0; t < plan.taskCount(); ++t) all.push_back(t);
  const std::vector<std::size_t>& chosen = tasks.empty() ? all : tasks;
  if (chosen.empty()) throw std::runtime_error("no task to submit");
  std::vector<std::string> argv =
      commonOptions(plan, options, name, dir / "cluster" / "task-%A_%a.out");
  std::string spec = arraySpec(chosen);
  if (options.max_parallel > 0) spec += "%" + std::to_string(options.max_parallel);
  argv.push_back("--array=" + spec);
  argv.push_back("--wrap=exec " + shellQuoted(plan.rowsim.string()) + " sweep-case " +
                 shellQuoted(dir.string()) + " \"$SLURM_ARRAY_TASK_ID\"");
  return submit(argv);
}

std::string submitAfter(const std::string& after, const std::vector<std::string>& command,
                        const CasePlan& plan, const fs::path& dir, const SlurmOptions& options,
                        const std::string& name) {
  std::vector<std::string> argv = commonOptions(plan, options, name, dir / "cluster" / "%x-%j.out");
  argv.push_back("--dependency=afterany:" + after);
  std::vector<std::string> quoted;
  for (const std::string& word : command) quoted.push_back(shellQuoted(word));
  argv.push_back("--wrap=exec " + joined(quoted, " "));
  return submit(argv);
}

void waitForJobs(const std::vector<std::string>& jobs, const CasePlan& plan, bool quiet) {
  const bool terminal = !quiet && ::isatty(STDERR_FILENO) == 1;
  std::string last_line;
  try {
    for (;;) {
      // One line per pending array range or running task; none when all ended.
      const ToolOutput q =
          runTool({"squeue", "--noheader", "--format=%i %T", "--jobs=" + joined(jobs, ",")});
      if (q.status.signalled || q.status.code != 0) {
        // squeue refuses ids the controller has forgotten: they have ended.
        if (q.err.find("Invalid job id") != std::string::npos) break;
        throw std::runtime_error("squeue failed (" + q.status.describe() + "): " + q.err);
      }
      std::size_t running = 0;
      std::size_t listed = 0;
      std::istringstream lines(q.out);
      for (std::string line; std::getline(lines, line);) {
        if (line.empty()) continue;
        ++listed;
        running += line.find("RUNNING") != std::string::npos ? 1 : 0;
      }
      if (listed == 0) break;
      if (!quiet) {
        std::size_t finished = 0;
        std::error_code ec;
        for (const Case& c : plan.cases) finished += fs::exists(resultFileOf(c), ec) ? 1 : 0;
        std::ostringstream line;
        line << "slurm: " << finished << "/" << plan.cases.size()
             << " cases finished; tasks running: " << running;
        if (line.str() != last_line) {
          std::fprintf(stderr, terminal ? "\r%s   " : "%s\n", line.str().c_str());
          last_line = line.str();
        }
      }
      sleepUntil(std::chrono::steady_clock::now() + kPollInterval);
    }
  } catch (const Interrupted&) {
    cancelJobs(jobs);
    throw;
  }
  if (terminal && !last_line.empty()) std::fprintf(stderr, "\n");
}

std::vector<std::size_t> tasksOfCases(const CasePlan& plan, const std::vector<std::size_t>& cases) {
  std::set<std::size_t> tasks;
  for (const std::size_t i : cases) tasks.insert(plan.taskOfCase(i));
  return {tasks.begin(), tasks.end()};
}

}  // namespace rowsim::app
