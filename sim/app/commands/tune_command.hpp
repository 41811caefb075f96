#pragma once
// `rowsim tune TUNE.yaml [--out DIR] [-j N | --engine slurm ...]`: searches
// the tune file's keys (sim/app/studies/tune_spec.hpp) for the smallest objective
// with NLopt's derivative-free methods. Integer keys are searched as a grid,
// each of their combinations with its own continuous search of the real
// keys; every candidate runs on the same seeds (common random numbers). The
// best, and the base scenario's own values, are then run again on fresh
// seeds. Writes DIR/tune.csv (every candidate), DIR/best.yaml (the best
// keys as overrides), DIR/convergence.png and DIR/report.html; exit 0, or
// 2 on an error.

#include "sim/app/studies/tune_study.hpp"

namespace CLI {
class App;
}

namespace rowsim::app {

// The command's options are the study's parameters.
using TuneRequest = TuneRun;

void addTuneCommand(CLI::App& app, TuneRequest& request);
int tuneCommand(const TuneRequest& request);

}  // namespace rowsim::app
