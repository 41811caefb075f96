#include "sim/app/commands/validate_command.hpp"

#include <CLI/CLI.hpp>

namespace rowsim::app {

void addValidateCommand(CLI::App& app, ValidateRequest& request) {
  CLI::App* validate =
      app.add_subcommand("validate", "Reproduce the thesis's experiments and check the bands");
  validate->add_option("--out", request.out_dir, "output folder (default out/validate)");
  addEngineOptions(*validate, request.engine);
  validate
      ->add_option("--seeds", request.seeds,
                   "seeds per experiment (the thesis bands apply to the mean)")
      ->check(CLI::Range(1, 100));
  validate->add_flag(
      "--no-beyond", request.no_beyond,
      "skip the runs beyond the thesis (faster travel: thesis_references.yaml's beyond)");
  validate->add_flag("--quiet", request.quiet, "no progress on the terminal");
  validate->add_flag("--all-files", request.all_files,
                     "every run keeps its CSVs (trace, faces, stations, psd), not only the runs "
                     "whose plots validate shows; the others keep summary.json alone");
  validate->add_option("--set", request.sets,
                       "override a scenario key in every run, e.g. --set "
                       "hydraulics.spool_hysteresis_v=0.5 (an experiment's own keys win)");
}

int validateCommand(const ValidateRequest& request) { return runValidation(request); }

}  // namespace rowsim::app
