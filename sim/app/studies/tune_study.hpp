#pragma once
// tune's study: a search of the tune file's keys (tune_spec.hpp) for the
// smallest objective with NLopt's derivative-free methods, every candidate
// run on an engine on the same seeds, the best and the base run again on
// fresh seeds; its outputs tune.csv, best.yaml, convergence.png and
// report.html.

#include <string>

#include "sim/app/engines/case_engine.hpp"

namespace rowsim::app {

struct TuneRun {
  std::string file;
  std::string out_dir;  // empty: out/<tune name>
  EngineOptions engine;
  bool quiet = false;
};

// Searches and writes the outputs into the run's folder; 0, or throws on
// an error.
int runTune(const TuneRun& run);

}  // namespace rowsim::app
