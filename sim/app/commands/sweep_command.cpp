#include "sim/app/commands/sweep_command.hpp"

#include <CLI/CLI.hpp>

#include "sim/app/engines/case_plan.hpp"
#include "sim/app/studies/sweep_study.hpp"
#include "sim/core/input_error.hpp"

namespace rowsim::app {

void addSweepCommand(CLI::App& app, SweepRequest& request) {
  CLI::App* sweep =
      app.add_subcommand("sweep", "Run a parameter sweep (base scenario x grid of overrides)");
  sweep->add_option("sweep", request.file, "sweep file (YAML)");
  sweep->add_option("--out", request.out_dir, "output folder (default out/<sweep name>)");
  addEngineOptions(*sweep, request.engine);
  sweep->add_flag("--wait", request.wait,
                  "slurm: follow the jobs and end with the sweep's exit code");
  sweep
      ->add_option("--collect", request.collect_dir,
                   "collect a Slurm sweep's results in DIR (sweep.csv, sweep.json, report)")
      ->type_name("DIR");
  sweep
      ->add_option("--resubmit-failed", request.resubmit_dir,
                   "rerun, on Slurm, the cases of DIR without a result or that failed to run")
      ->type_name("DIR");
  sweep->add_option("--max-cases", request.max_cases, "run a sweep of up to this many cases")
      ->check(CLI::PositiveNumber);
  sweep->add_flag("--quiet", request.quiet, "no progress on the terminal");
}

void addSweepCaseCommand(CLI::App& app, SweepCaseRequest& request) {
  CLI::App* command = app.add_subcommand(
      "sweep-case", "Run one task of a planned sweep (what each Slurm array task runs)");
  command->add_option("dir", request.dir, "the sweep's output folder (with cluster/plan.json)")
      ->required();
  command->add_option("task", request.task, "the task's index ($SLURM_ARRAY_TASK_ID)")->required();
}

int sweepCaseCommand(const SweepCaseRequest& request) {
  runPlannedTask(readCasePlan(request.dir), request.task);
  return 0;
}

int sweepCommand(const SweepRequest& request) {
  const int given = (request.file.empty() ? 0 : 1) + (request.collect_dir.empty() ? 0 : 1) +
                    (request.resubmit_dir.empty() ? 0 : 1);
  if (given != 1) {
    throw InputError(std::string("rowsim sweep"),
                     "give exactly one of: a sweep file, --collect DIR, --resubmit-failed DIR");
  }
  if (!request.collect_dir.empty()) {
    return collectSweep(std::filesystem::absolute(request.collect_dir).lexically_normal(),
                        request.quiet);
  }
  const SweepRun how{request.engine, request.wait, request.quiet};
  if (!request.resubmit_dir.empty()) return resubmitFailedSweepCases(request.resubmit_dir, how);

  const SweepSpec spec = loadSweep(request.file, request.max_cases);
  const std::filesystem::path out = request.out_dir.empty()
                                        ? std::filesystem::path("out") / spec.name
                                        : std::filesystem::path(request.out_dir);
  return runSweep(spec, out, how);
}

}  // namespace rowsim::app
