#pragma once
// `rowsim validate [--out DIR] [-j N | --engine slurm ...] [--seeds K] [--no-beyond]`: every
// experiment of the thesis that rowsim reproduces, each over K seeds, set
// side by side with the thesis's figures and their bands. Writes
// DIR/validation.md (the table), DIR/validation.json and DIR/plots/; exit 1
// when any band fails, 2 on an error.

#include <string>
#include <vector>

#include "sim/app/engines/case_engine.hpp"

namespace CLI {
class App;
}

namespace rowsim::app {

struct ValidateRequest {
  std::string out_dir = "out/validate";
  EngineOptions engine;  // local -j N, or a Slurm job array it waits for
  int seeds = 10;
  bool no_beyond = false;  // skip the runs beyond the thesis (2.0-3.0 m/s)
  bool quiet = false;
  // KEY=VALUE for every run (e.g. another valve's figures), given before
  // each experiment's own keys, so an experiment's grid still sets its own.
  std::vector<std::string> sets;
};

void addValidateCommand(CLI::App& app, ValidateRequest& request);
int validateCommand(const ValidateRequest& request);

}  // namespace rowsim::app
