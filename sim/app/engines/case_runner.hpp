#pragma once
// Runs many scenario cases in parallel, each as its own `rowsim run`
// process (exec'd, or a forked copy entering the same command line): a
// case's results do not depend on how many run beside it, a crash in one
// cannot take the others down, and each case is exactly a run a user could
// repeat by hand.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace rowsim::app {

struct Case {
  std::string label;                  // short name, also the folder name
  std::filesystem::path scenario;     // scenario file
  std::vector<std::string> sets;      // key=value overrides
  std::filesystem::path out;          // its output folder
  bool report = false;                // also write its plots and report.html
  bool summary_only = false;          // write summary.json alone (rowsim run --summary-only)
  std::filesystem::path origin = {};  // the file `scenario` is a snapshot of; empty: none
};

struct CaseResult {
  int exit_code = -1;      // rowsim run's exit code (0, 1, 2), or 128 + signal
  nlohmann::json summary;  // summary.json when the run wrote one, else null
  std::string log;         // what the run printed on stderr
};

// The command line a case enters in a forked copy of this process, as
// `rowsim run ...` enters main (argv[0] the rowsim executable, argv[argc]
// null): main's. Returns the exit code, standard output flushed.
using CommandLine = int (*)(int argc, char** argv);

// Lets cases start as forked copies of this process that enter
// `command_line`, where each would otherwise exec `rowsim run`: a copy has
// rowsim's libraries loaded and relocated already, which costs an exec'd
// case 10 ms, as much as a short rig run's whole step loop. A copy is still
// its own process in its own process group, so a crash or a signal costs
// one case, and it writes what the exec'd run writes, byte for byte. Cases
// exec instead while nothing is registered, while this process runs more
// than one thread, or where the environment has ROWSIM_CASE_START=exec.
void startCasesThrough(CommandLine command_line);

// The running rowsim executable [absolute]: what runs every case.
std::filesystem::path selfExecutable();

// A finished case's result: its exit code and log, and its summary.json
// when it wrote one (exit code 0 or 1).
CaseResult finishedCase(const Case& c, int exit_code, std::string log);

// The threads each case may use when `jobs` run at once on this machine:
// side by side they share the CPUs, so one each; one at a time, what a run
// takes by itself (rowsim run --threads).
int caseThreads(int jobs);

// Runs every case with at most `jobs` at once, each on `threads` threads
// (rowsim run --threads); prints progress lines on a terminal unless
// quiet. Results are in the order of `cases`.
std::vector<CaseResult> runCases(const std::vector<Case>& cases, int jobs, int threads, bool quiet);

}  // namespace rowsim::app
