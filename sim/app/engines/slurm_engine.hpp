#pragma once
// Cases on a Slurm cluster: a plan's tasks submitted as one job array with
// sbatch (each task `rowsim sweep-case DIR TASK`, the local engine's case
// code), a job that runs after it, and a wait on them with squeue. Every
// command honours SLURM_CONF and the cluster's defaults; the planned
// folder must lie on a file system the nodes share.

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "sim/app/engines/case_plan.hpp"

namespace rowsim::app {

struct SlurmOptions {
  std::string partition;   // empty: the cluster's default partition
  int time_limit_min = 0;  // per task [min]; 0: the partition's default
  int max_parallel = 0;    // tasks running at once; 0: as many as the cluster gives
};

// Most tasks in one array (Slurm's MaxArraySize is 1001 by default): more
// cases than this run several to a task.
inline constexpr std::size_t kMaxArrayTasks = 1000;

// Throws InputError unless sbatch, squeue and scancel are on PATH.
void requireSlurmTools();

// Submits the plan's `tasks` (empty: all of them) as one job array named
// `name`, task logs in DIR/cluster/; returns its job id. Throws
// std::runtime_error with sbatch's message when it refuses.
std::string submitTaskArray(const CasePlan& plan, const std::filesystem::path& dir,
                            const std::vector<std::size_t>& tasks, const SlurmOptions& options,
                            const std::string& name);

// Submits `command` (argv) as a job that starts when `after` has ended,
// however it ended; its log in DIR/cluster/. Returns its job id.
std::string submitAfter(const std::string& after, const std::vector<std::string>& command,
                        const CasePlan& plan, const std::filesystem::path& dir,
                        const SlurmOptions& options, const std::string& name);

// Waits until none of `jobs` is pending or running, with a progress line
// (the plan's cases that have a result) unless quiet. On Ctrl-C it cancels
// the jobs (scancel) and throws Interrupted.
void waitForJobs(const std::vector<std::string>& jobs, const CasePlan& plan, bool quiet);

// The tasks holding `cases` (indices), each once, in order.
std::vector<std::size_t> tasksOfCases(const CasePlan& plan, const std::vector<std::size_t>& cases);

}  // namespace rowsim::app
