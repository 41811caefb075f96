#pragma once
// Runs many scenario cases in parallel, each as its own `rowsim run`
// process: a case's results do not depend on how many run beside it, a
// crash in one cannot take the others down, and each case is exactly a run
// a user could repeat by hand.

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
  std::filesystem::path origin = {};  // the file `scenario` is a snapshot of; empty: none
};

struct CaseResult {
  int exit_code = -1;      // rowsim run's exit code (0, 1, 2), or 128 + signal
  nlohmann::json summary;  // summary.json when the run wrote one, else null
  std::string log;         // what the run printed on stderr
};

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
