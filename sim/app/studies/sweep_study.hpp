#pragma once
// A sweep's study: its cases from the spec (each running the base
// scenario's snapshot in the sweep's folder), run on an engine, and its
// outputs: sweep.csv, sweep.json, the Bode data and plot of a crank sweep
// over frequency, report.html. On Slurm the cases run as one job array
// that writes into the sweep's folder and a job after it collects the
// outputs; the sweep is then followed only when asked.

#include <filesystem>

#include "sim/app/engines/case_engine.hpp"
#include "sim/app/studies/sweep.hpp"

namespace rowsim::app {

struct SweepRun {
  EngineOptions engine;
  bool wait = false;   // Slurm: follow the jobs to the end
  bool quiet = false;  // no progress on the terminal
};

// Runs the sweep into `out`. 0: every case ran and met its expectations;
// 1: some expectation failed; 2: a case failed to run (the others' results
// are kept). Submitted to Slurm without `wait`: 0 once the jobs are in.
int runSweep(const SweepSpec& spec, const std::filesystem::path& out, const SweepRun& how);

// Collects a Slurm sweep's results into its folder `dir` (written beside
// it first, then moved in, then the folder sealed); the sweep's exit code.
int collectSweep(const std::filesystem::path& dir, bool quiet);

// Reruns, on Slurm, the cases of the sweep in `dir` without a result or
// that failed to run, and collects again.
int resubmitFailedSweepCases(const std::filesystem::path& dir, const SweepRun& how);

}  // namespace rowsim::app
