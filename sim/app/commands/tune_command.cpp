#include "sim/app/commands/tune_command.hpp"

#include <CLI/CLI.hpp>

namespace rowsim::app {

void addTuneCommand(CLI::App& app, TuneRequest& request) {
  CLI::App* tune = app.add_subcommand(
      "tune",
      "Search controller keys for the smallest objective (NLopt), then check on fresh seeds");
  tune->add_option("tune", request.file, "tune file (YAML)")->required();
  tune->add_option("--out", request.out_dir, "output folder (default out/<tune name>)");
  addEngineOptions(*tune, request.engine);
  tune->add_flag("--quiet", request.quiet, "no progress on the terminal");
}

int tuneCommand(const TuneRequest& request) { return runTune(request); }

}  // namespace rowsim::app
