#pragma once
// `rowsim sweep SWEEP.yaml [--out DIR] [-j N] [--max-cases N]`: every case of a sweep in
// parallel, one folder per case, and DIR/sweep.csv, DIR/sweep.json with
// every case's parameters and metrics; for crank sweeps over frequency also
// the Bode data, the -3 dB bandwidth and bode.png.
//
// `--engine slurm [--partition P] [--time-limit MIN] [--max-parallel K]
// [--wait]`: the cases as one Slurm job array (`rowsim sweep-case DIR
// TASK` per task) and a job after it that collects the same outputs
// (`rowsim sweep --collect DIR`); `--resubmit-failed DIR` reruns the cases
// that have no result or failed to run, and collects again.

#include <cstddef>
#include <string>

#include "sim/app/engines/case_engine.hpp"
#include "sim/app/studies/sweep.hpp"

namespace CLI {
class App;
}

namespace rowsim::app {

struct SweepRequest {
  std::string file;
  std::string out_dir;  // empty: out/<sweep name>
  EngineOptions engine;
  std::size_t max_cases = kDefaultMaxSweepCases;  // more cases are refused
  bool wait = false;                              // slurm: follow the jobs to the end
  std::string collect_dir;                        // collect a Slurm sweep's results
  std::string resubmit_dir;                       // rerun a Slurm sweep's failed cases
  bool quiet = false;
};

struct SweepCaseRequest {
  std::string dir;  // a folder with a case plan
  std::size_t task = 0;
};

void addSweepCommand(CLI::App& app, SweepRequest& request);
void addSweepCaseCommand(CLI::App& app, SweepCaseRequest& request);
// `rowsim sweep-case DIR TASK`: runs one task of a planned sweep.
int sweepCaseCommand(const SweepCaseRequest& request);
// 0: every case ran and met its expectations; 1: some expectation failed;
// 2: a case failed to run (the others' results are kept); throws InputError
// on bad input (main makes it exit 2 with the message).
int sweepCommand(const SweepRequest& request);

}  // namespace rowsim::app
