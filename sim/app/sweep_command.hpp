#pragma once
// `rowsim sweep SWEEP.yaml [--out DIR] [-j N] [--max-cases N]`: every case of a sweep in
// parallel, one folder per case, and DIR/sweep.csv, DIR/sweep.json with
// every case's parameters and metrics; for crank sweeps over frequency also
// the Bode data, the -3 dB bandwidth and bode.png.

#include <cstddef>
#include <string>

#include "sim/app/sweep.hpp"

namespace CLI {
class App;
}

namespace rowsim::app {

struct SweepRequest {
  std::string file;
  std::string out_dir;  // empty: out/<sweep name>
  int jobs = 1;
  std::size_t max_cases = kDefaultMaxSweepCases;  // more cases are refused
  bool quiet = false;
};

void addSweepCommand(CLI::App& app, SweepRequest& request);
// 0: every case ran and met its expectations; 1: some expectation failed;
// 2: a case failed to run (the others' results are kept); throws InputError
// on bad input (main makes it exit 2 with the message).
int sweepCommand(const SweepRequest& request);

}  // namespace rowsim::app
