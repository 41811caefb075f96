#include "sim/app/engines/case_plan.hpp"

#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <system_error>

#include "sim/core/input_error.hpp"
#include "sim/run/outputs.hpp"

namespace rowsim::app {
namespace {

namespace fs = std::filesystem;

nlohmann::json caseToJson(const Case& c) {
  return {{"label", c.label},
          {"scenario", c.scenario.string()},
          {"origin", c.origin.string()},
          {"sets", c.sets},
          {"out", c.out.string()},
          {"report", c.report},
          {"summary_only", c.summary_only}};
}

Case caseFromJson(const nlohmann::json& j) {
  Case c;
  c.label = j.at("label").get<std::string>();
  c.scenario = j.at("scenario").get<std::string>();
  c.origin = j.value("origin", std::string());
  c.sets = j.at("sets").get<std::vector<std::string>>();
  c.out = j.at("out").get<std::string>();
  c.report = j.at("report").get<bool>();
  c.summary_only = j.value("summary_only", false);  // a plan from before it: every file
  return c;
}

// Written beside its final name and renamed into place: a reader sees the
// whole file or none.
void writeJsonAtomically(const nlohmann::json& json, const fs::path& file) {
  const fs::path partial = file.parent_path() / ("." + file.filename().string() + ".partial-" +
                                                 std::to_string(::getpid()));
  run::writeJson(json, partial);
  fs::rename(partial, file);
}

// The plan of a folder that was copied or moved from `made_for` to
// plan.folder: its cases' outputs moved along with it.
void moveCasesInto(CasePlan& plan, const fs::path& made_for, const fs::path& file) {
  for (std::size_t i = 0; i < plan.cases.size(); ++i) {
    Case& c = plan.cases[i];
    // A plan from before plans recorded their folder: its outputs must lie here.
    const fs::path inside = c.out.lexically_relative(made_for.empty() ? plan.folder : made_for);
    if (inside.empty() || inside.is_absolute() || *inside.begin() == "..") {
      throw InputError(file,
                       "this plan was made for " +
                           (made_for.empty() ? std::string("another folder") : made_for.string()) +
                           " and its case " + std::to_string(i) + " writes to " + c.out.string() +
                           ", outside it: run it from that folder");
    }
    c.out = plan.folder / inside;
    // A sweep's snapshot of its base scenario lies in the folder too.
    const fs::path scenario_inside =
        c.scenario.lexically_relative(made_for.empty() ? plan.folder : made_for);
    if (!scenario_inside.empty() && *scenario_inside.begin() != "..") {
      c.scenario = plan.folder / scenario_inside;
    }
  }
}

}  // namespace

std::size_t CasePlan::taskCount() const {
  return cases.empty() ? 0 : (cases.size() + cases_per_task - 1) / cases_per_task;
}

std::pair<std::size_t, std::size_t> CasePlan::casesOfTask(std::size_t task) const {
  const std::size_t first = std::min(task * cases_per_task, cases.size());
  return {first, std::min(first + cases_per_task, cases.size())};
}

fs::path planFile(const fs::path& dir) { return dir / "cluster" / "plan.json"; }

std::size_t casesPerTask(std::size_t case_count, std::size_t max_tasks) {
  return std::max<std::size_t>(1,
                               (case_count + max_tasks - 1) / std::max<std::size_t>(max_tasks, 1));
}

void writeCasePlan(const CasePlan& plan, const fs::path& dir) {
  nlohmann::json j;
  j["rowsim"] = plan.rowsim.string();
  j["working_dir"] = plan.working_dir.string();
  j["folder"] = (plan.folder.empty() ? fs::absolute(dir) : plan.folder).lexically_normal().string();
  j["cases_per_task"] = plan.cases_per_task;
  j["cases"] = nlohmann::json::array();
  for (const Case& c : plan.cases) j["cases"].push_back(caseToJson(c));
  j["about"] = plan.about;
  fs::create_directories(planFile(dir).parent_path());
  writeJsonAtomically(j, planFile(dir));
}

CasePlan readCasePlan(const fs::path& dir) {
  const fs::path file = planFile(dir);
  std::ifstream in(file);
  if (!in) throw InputError(file, "no case plan here: is this a folder rowsim planned for Slurm?");
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  try {
    CasePlan plan;
    plan.rowsim = j.at("rowsim").get<std::string>();
    plan.working_dir = j.at("working_dir").get<std::string>();
    plan.cases_per_task = std::max<std::size_t>(1, j.at("cases_per_task").get<std::size_t>());
    for (const auto& c : j.at("cases")) plan.cases.push_back(caseFromJson(c));
    plan.about = j.value("about", nlohmann::json());
    plan.folder = fs::absolute(dir).lexically_normal();
    const fs::path made_for =
        j.contains("folder") ? fs::path(j.at("folder").get<std::string>()) : fs::path();
    if (made_for != plan.folder) moveCasesInto(plan, made_for, file);
    return plan;
  } catch (const nlohmann::json::exception& e) {
    throw InputError(file, std::string("unreadable case plan: ") + e.what());
  }
}

fs::path resultFileOf(const Case& c) {
  return c.out.parent_path() / ("." + c.out.filename().string() + ".result.json");
}

void runPlannedTask(const CasePlan& plan, std::size_t task) {
  if (task >= plan.taskCount()) {
    throw InputError(std::string("sweep-case"), "task " + std::to_string(task) +
                                                    " is not in the plan (it has " +
                                                    std::to_string(plan.taskCount()) + " tasks)");
  }
  std::error_code ec;
  fs::current_path(plan.working_dir, ec);  // as the engine that planned it
  const auto [first, last] = plan.casesOfTask(task);
  for (std::size_t i = first; i < last; ++i) {
    // A Slurm task is given one CPU (--cpus-per-task=1), whatever its
    // affinity mask shows where the cluster does not bind tasks to theirs.
    const CaseResult r = runCases({plan.cases[i]}, 1, 1, true).front();
    writeJsonAtomically({{"exit_code", r.exit_code}, {"log", r.log}}, resultFileOf(plan.cases[i]));
  }
}

std::vector<CaseResult> plannedResults(const CasePlan& plan) {
  std::vector<CaseResult> results;
  for (const Case& c : plan.cases) {
    std::ifstream in(resultFileOf(c));
    const nlohmann::json j =
        in ? nlohmann::json::parse(in, nullptr, false) : nlohmann::json(nullptr);
    if (!j.is_object() || !j["exit_code"].is_number_integer()) {
      CaseResult missing;
      missing.log =
          "no result: its task did not finish (failed, cancelled or past its time "
          "limit; see the task's log in cluster/)\n";
      results.push_back(missing);
      continue;
    }
    results.push_back(finishedCase(c, j["exit_code"].get<int>(), j.value("log", "")));
  }
  return results;
}

void forgetResults(const CasePlan& plan, const std::vector<std::size_t>& indices) {
  std::error_code ec;
  for (const std::size_t i : indices) fs::remove(resultFileOf(plan.cases.at(i)), ec);
}

}  // namespace rowsim::app
