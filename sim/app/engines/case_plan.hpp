#pragma once
// A plan of cases written into an output folder, so that other processes
// (the tasks of a Slurm job array, on any node that shares the folder) run
// them with the very code the local engine runs (runCases), and a later
// process collects their results.
//
// DIR/cluster/plan.json holds everything a task needs: the rowsim
// executable, each case's scenario (absolute), overrides and output folder,
// and how many cases one task runs. It records the folder it was made for;
// read from a copy of that folder (or a moved one), its cases' outputs are
// taken to lie in the copy, so a copy never writes into the original. A task that ran case i leaves
// its exit code and log in the hidden file beside the case's folder (resultFileOf); a case without
// one did not finish.

#include <cstddef>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <vector>

#include "sim/app/engines/case_runner.hpp"

namespace rowsim::app {

struct CasePlan {
  std::filesystem::path rowsim;       // the executable the tasks run [absolute]
  std::filesystem::path working_dir;  // where relative paths in overrides resolve [absolute]
  std::vector<Case> cases;            // scenario and out absolute
  std::filesystem::path folder;       // the folder the plan is made for [absolute]; empty: DIR
  std::size_t cases_per_task = 1;     // task k runs cases k*n .. k*n + n - 1
  nlohmann::json about;               // what the collector needs (e.g. the sweep's spec)

  std::size_t taskCount() const;
  // The cases task `task` runs: [first, last).
  std::pair<std::size_t, std::size_t> casesOfTask(std::size_t task) const;
  std::size_t taskOfCase(std::size_t index) const { return index / cases_per_task; }
};

// The plan's file inside a planned folder.
std::filesystem::path planFile(const std::filesystem::path& dir);

// Cases per task such that at most `max_tasks` tasks run `case_count` cases.
std::size_t casesPerTask(std::size_t case_count, std::size_t max_tasks);

void writeCasePlan(const CasePlan& plan, const std::filesystem::path& dir);
// Throws InputError naming the file when `dir` holds no readable plan, or
// when `dir` is not the plan's folder and a case's output lies outside that
// folder (it cannot be moved along into `dir`).
CasePlan readCasePlan(const std::filesystem::path& dir);

// The hidden file with a finished case's exit code and log.
std::filesystem::path resultFileOf(const Case& c);

// Runs the cases of `task` one after the other, exactly as runCases runs
// them, and writes each one's result file (`rowsim sweep-case DIR TASK`).
void runPlannedTask(const CasePlan& plan, std::size_t task);

// Every case's result: from its result file and its summary.json; a case
// without a result file has exit_code -1 and a log saying so.
std::vector<CaseResult> plannedResults(const CasePlan& plan);

// Forgets the results of `indices` (their result files), before they run again.
void forgetResults(const CasePlan& plan, const std::vector<std::size_t>& indices);

}  // namespace rowsim::app
