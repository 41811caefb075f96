#pragma once
// Where a command's cases run: on this machine (`--engine local -j N`, the
// default) or on a Slurm cluster (`--engine slurm`, one job array), with
// the options every case-running command (sweep, validate, tune) shares.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sim/app/engines/case_plan.hpp"
#include "sim/app/engines/case_runner.hpp"
#include "sim/app/engines/slurm_engine.hpp"

namespace CLI {
class App;
}

namespace rowsim::app {

struct EngineOptions {
  std::string engine = "local";  // "local" or "slurm"
  int jobs = 1;                  // local: cases at once
  SlurmOptions slurm;
  bool onSlurm() const { return engine == "slurm"; }
};

// --engine, -j/--jobs, --partition, --time-limit, --max-parallel.
void addEngineOptions(CLI::App& command, EngineOptions& options);

// The plan of `cases` (paths made absolute, this executable, the working
// folder, at most kMaxArrayTasks tasks), carrying `about`.
CasePlan planCases(const std::vector<Case>& cases, nlohmann::json about);

// Runs `cases` on the engine and returns once every one has a result, in
// their order. Slurm: the plan goes into `plan_dir` (on a shared file
// system, as the cases' folders), one job array named `name` runs it and
// this process waits for it.
std::vector<CaseResult> runCasesOn(const EngineOptions& options, const std::vector<Case>& cases,
                                   const std::filesystem::path& plan_dir, const std::string& name,
                                   bool quiet);

}  // namespace rowsim::app
