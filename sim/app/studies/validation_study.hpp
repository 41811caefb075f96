#pragma once
// validate's study: every experiment of the thesis that rowsim reproduces,
// each over K seeds, run on an engine and set side by side with the
// thesis's figures and their bands (scenarios/validation/
// thesis_references.yaml). Writes DIR/validation.md (the table),
// DIR/validation.json and DIR/plots/.

#include <string>
#include <vector>

#include "sim/app/engines/case_engine.hpp"

namespace rowsim::app {

struct ValidationRun {
  std::string out_dir = "out/validate";
  EngineOptions engine;  // local -j N, or a Slurm job array it waits for
  int seeds = 10;
  bool no_beyond = false;  // skip the runs beyond the thesis (2.0-3.0 m/s)
  bool quiet = false;
  // Every run keeps its CSVs; else only the runs whose plots validate shows
  // do, and the others write their summary.json alone (all validate reads).
  bool all_files = false;
  // KEY=VALUE for every run (e.g. another valve's figures), given before
  // each experiment's own keys, so an experiment's grid still sets its own.
  std::vector<std::string> sets;
};

// 0: every band holds; 1: a band fails. Throws on an error (a bad --set
// before anything is written).
int runValidation(const ValidationRun& run);

}  // namespace rowsim::app
