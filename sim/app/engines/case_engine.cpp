#include "sim/app/engines/case_engine.hpp"

#include <CLI/CLI.hpp>
#include <iostream>

namespace rowsim::app {

void addEngineOptions(CLI::App& command, EngineOptions& options) {
  command.add_option("--engine", options.engine, "where the cases run: local (default) or slurm")
      ->check(CLI::IsMember({"local", "slurm"}));
  command.add_option("-j,--jobs", options.jobs, "local: cases run at once")
      ->check(CLI::Range(1, 256));
  command.add_option("--partition", options.slurm.partition, "slurm: the partition")
      ->type_name("P");
  command
      .add_option("--time-limit", options.slurm.time_limit_min,
                  "slurm: each task's time limit in minutes")
      ->check(CLI::Range(1, 100000))
      ->type_name("MIN");
  command
      .add_option("--max-parallel", options.slurm.max_parallel,
                  "slurm: tasks running at once (the array's %K)")
      ->check(CLI::Range(1, 100000))
      ->type_name("K");
}

CasePlan planCases(const std::vector<Case>& cases, nlohmann::json about) {
  CasePlan plan;
  plan.rowsim = selfExecutable();
  plan.working_dir = std::filesystem::current_path();
  for (Case c : cases) {
    c.scenario = std::filesystem::absolute(c.scenario);  // as the local engine names it
    c.out = std::filesystem::absolute(c.out);
    plan.cases.push_back(c);
  }
  plan.cases_per_task = casesPerTask(cases.size(), kMaxArrayTasks);
  plan.about = std::move(about);
  return plan;
}

std::vector<CaseResult> runCasesOn(const EngineOptions& options, const std::vector<Case>& cases,
                                   const std::filesystem::path& plan_dir, const std::string& name,
                                   bool quiet) {
  if (!options.onSlurm()) return runCases(cases, options.jobs, caseThreads(options.jobs), quiet);
  requireSlurmTools();
  const CasePlan plan = planCases(cases, nullptr);
  writeCasePlan(plan, plan_dir);
  const std::string job = submitTaskArray(plan, plan_dir, {}, options.slurm, name);
  if (!quiet) {
    std::cerr << name << ": " << plan.cases.size() << " cases in " << plan.taskCount()
              << " Slurm tasks, job " << job << "\n";
  }
  waitForJobs({job}, plan, quiet);
  return plannedResults(plan);
}

}  // namespace rowsim::app
