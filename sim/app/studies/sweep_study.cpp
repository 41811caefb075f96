#include "sim/app/studies/sweep_study.hpp"

#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <set>

#include "render/reports/html/report.hpp"
#include "render/reports/plot/figure_writer.hpp"
#include "render/reports/plot/thesis_figures.hpp"
#include "sim/app/engines/case_plan.hpp"
#include "sim/app/engines/case_runner.hpp"
#include "sim/app/files/output_folder.hpp"
#include "sim/app/studies/validation_references.hpp"
#include "sim/core/input_error.hpp"
#include "sim/input/input_file.hpp"
#include "sim/metrics/bode.hpp"
#include "sim/run/outputs.hpp"

namespace rowsim::app {
namespace {

// Bode data per group of the other swept keys (e.g. per dead band).
nlohmann::json bodeData(const SweepSpec& spec, const std::vector<CaseResult>& results,
                        const std::filesystem::path& dir) {
  const std::string kFrequency = "rig.frequency_hz";
  nlohmann::json out = nlohmann::json::array();
  if (std::find(spec.swept_keys.begin(), spec.swept_keys.end(), kFrequency) ==
      spec.swept_keys.end()) {
    return out;
  }
  std::map<std::string, std::vector<metrics::BodePoint>> groups;
  for (std::size_t i = 0; i < results.size(); ++i) {
    const nlohmann::json& m =
        results[i].summary.is_object() ? results[i].summary["metrics"] : nlohmann::json();
    if (!m.is_object() || !m["gain_db"].is_number() || !m["phase_lag_deg"].is_number()) continue;
    std::string group;
    for (const auto& [k, v] : spec.cases[i].sets) {
      if (k != kFrequency &&
          std::find(spec.swept_keys.begin(), spec.swept_keys.end(), k) != spec.swept_keys.end()) {
        group += (group.empty() ? "" : ", ") + k + " = " + v;
      }
    }
    groups[group].push_back({m["frequency_hz"].get<double>(), m["gain_db"].get<double>(),
                             m["phase_lag_deg"].get<double>()});
  }
  std::vector<plot::BodeSeries> series;
  for (auto& [group, points] : groups) {
    const metrics::Bandwidth bw = metrics::bandwidth3dB(points);
    nlohmann::json g;
    g["group"] = group;
    for (const auto& p : points) {
      g["points"].push_back({{"frequency_hz", p.frequency_hz},
                             {"gain_db", p.gain_db},
                             {"phase_lag_deg", p.phase_lag_deg}});
    }
    g["bandwidth_found"] = bw.found;
    g["beyond_measured_range"] = bw.beyond_measured_range;
    g["bandwidth_3db_hz"] =
        bw.found ? nlohmann::json(bw.bandwidth_3db_hz) : nlohmann::json(nullptr);
    g["phase_lag_at_bandwidth_deg"] =
        bw.found ? nlohmann::json(bw.phase_lag_deg) : nlohmann::json(nullptr);
    g["highest_in_band_hz"] =
        bw.found ? nlohmann::json(bw.highest_in_band_hz) : nlohmann::json(nullptr);
    g["highest_in_band_phase_lag_deg"] =
        bw.found ? nlohmann::json(bw.highest_in_band_phase_lag_deg) : nlohmann::json(nullptr);
    out.push_back(g);
    series.push_back({group.empty() ? "rowsim" : group, points, bw});
  }
  if (!series.empty() && series.front().points.size() >= 2) {
    // Figure 6.30's reading, from the thesis reference file.
    const ThesisBodePoint reading = thesisBodePoint(loadReferences(thesisReferencesFile()).rows);
    const plot::BodeSeries thesis{reading.label, {reading.point}, std::nullopt};
    plot::writeFigure(plot::bodeFigure(spec.name + ": frequency response", series, {thesis}),
                      dir / "bode");
  }
  return out;
}

void writeSweepCsv(const SweepSpec& spec, const std::vector<CaseResult>& results,
                   const std::filesystem::path& file) {
  // RFC 4180: a field holding a comma, quote, CR or LF is quoted, its quotes doubled.
  auto field = [](const std::string& text) {
    if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
    std::string quoted = "\"";
    for (const char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
    return quoted + "\"";
  };
  std::vector<std::string> metric_names;
  std::set<std::string> seen;
  for (const auto& r : results) {
    if (!r.summary.is_object()) continue;
    for (const auto& [k, v] : r.summary["metrics"].items()) {
      if (v.is_number() && seen.insert(k).second) metric_names.push_back(k);
    }
  }
  std::ofstream out(file);
  out << "case,exit_code";
  for (const auto& k : spec.swept_keys) out << "," << field(k);
  for (const auto& k : metric_names) out << "," << field(k);
  out << "\n";
  for (std::size_t i = 0; i < results.size(); ++i) {
    out << i << "," << results[i].exit_code;
    for (const auto& k : spec.swept_keys) {
      std::string value;
      for (const auto& [key, v] : spec.cases[i].sets) {
        if (key == k) value = v;
      }
      out << "," << field(value);
    }
    for (const auto& k : metric_names) {
      out << ",";
      if (results[i].summary.is_object() && results[i].summary["metrics"].contains(k) &&
          results[i].summary["metrics"][k].is_number()) {
        out << results[i].summary["metrics"][k].dump();
      }
    }
    out << "\n";
  }
  if (!out) throw std::runtime_error(file.string() + ": write failed");
}

// DIR/report.html: the cases' parameters and headline metrics, and the
// Bode plot when there is one.
void writeSweepReport(const SweepSpec& spec, const nlohmann::json& json,
                      const std::filesystem::path& dir) {
  report::ReportPage page;
  page.title = "rowsim sweep: " + spec.name;
  page.subtitle =
      std::to_string(spec.cases.size()) + " cases from " + spec.base.filename().string();
  report::ReportSection overview;
  overview.heading = "Sweep";
  overview.facts = {{"sweep file", spec.source.string()}, {"base scenario", spec.base.string()}};
  for (const auto& g : json["bode"]) {
    const std::string group = g["group"].get<std::string>();
    overview.facts.emplace_back(
        "-3 dB bandwidth" + (group.empty() ? "" : " (" + group + ")"),
        g["bandwidth_3db_hz"].dump() + " Hz" +
            (g["beyond_measured_range"].get<bool>() ? " (at least: not reached)" : "") +
            ", phase lag " + g["phase_lag_at_bandwidth_deg"].dump() + " deg");
  }
  if (std::filesystem::exists(dir / "bode.png")) overview.images.push_back(dir / "bode.png");
  page.sections.push_back(overview);
  for (const auto& c : json["cases"]) {
    report::ReportSection section;
    section.heading = "case " + c["case"].dump() + ": " + c["label"].get<std::string>();
    section.facts.emplace_back("folder", c["folder"].get<std::string>());
    section.facts.emplace_back("exit code", c["exit_code"].dump());
    if (c.contains("metrics")) {
      for (const auto& [name, value] : c["metrics"].items()) {
        if (!value.is_number() || name == "physics_steps" || name == "laser_rays") continue;
        section.metrics.push_back({name, value.dump(), "", "", ""});
      }
    } else {
      section.preformatted = c.value("error", "");
    }
    page.sections.push_back(section);
  }
  report::writeReport(page, dir / "report.html");
}

// The spec in a plan, and back: what a collector needs of the sweep.
nlohmann::json specToJson(const SweepSpec& spec) {
  nlohmann::json j{{"name", spec.name},
                   {"source", spec.source.string()},
                   {"base", spec.base.string()},
                   {"swept_keys", spec.swept_keys}};
  j["cases"] = nlohmann::json::array();
  for (const SweepCase& c : spec.cases)
    j["cases"].push_back({{"label", c.label}, {"sets", c.sets}});
  return j;
}

SweepSpec specFromJson(const nlohmann::json& j, const std::filesystem::path& plan) {
  try {
    SweepSpec spec;
    spec.name = j.at("name").get<std::string>();
    spec.source = j.at("source").get<std::string>();
    spec.base = j.at("base").get<std::string>();
    spec.swept_keys = j.at("swept_keys").get<std::vector<std::string>>();
    for (const auto& c : j.at("cases")) {
      spec.cases.push_back({c.at("label").get<std::string>(),
                            c.at("sets").get<std::vector<std::pair<std::string, std::string>>>()});
    }
    return spec;
  } catch (const nlohmann::json::exception& e) {
    throw InputError(plan, std::string("not a sweep's plan: ") + e.what());
  }
}

// The base scenario as the sweep read it, once, in the sweep's folder:
// DIR/scenario/NAME.yaml. Every case runs these bytes (named after the
// base, its relative paths resolved from the base's folder), so editing the
// base while the sweep runs changes none of its cases.
std::filesystem::path snapshotOfBase(const SweepSpec& spec, const std::filesystem::path& dir) {
  return dir / "scenario" / spec.base.filename();
}

void writeSnapshotOfBase(const SweepSpec& spec, const std::filesystem::path& staging) {
  const std::string bytes = readInputFile(spec.base, "a scenario file (YAML)");
  const std::filesystem::path file = snapshotOfBase(spec, staging);
  std::filesystem::create_directories(file.parent_path());
  std::ofstream out(file, std::ios::binary);
  out << bytes;
  out.flush();
  if (!out) throw std::runtime_error(file.string() + ": write failed");
}

// The cases of `spec`, their folders DIR/cases/NNN, each running the
// snapshot of the base in DIR.
std::vector<Case> casesOf(const SweepSpec& spec, const std::filesystem::path& dir) {
  std::vector<Case> cases;
  for (std::size_t i = 0; i < spec.cases.size(); ++i) {
    std::string name = std::to_string(i);
    name.insert(0, name.size() < 3 ? 3 - name.size() : 0, '0');
    Case c{spec.cases[i].label, snapshotOfBase(spec, dir), {}, dir / "cases" / name};
    c.origin = spec.base;
    for (const auto& [k, v] : spec.cases[i].sets) c.sets.push_back(k + "=" + v);
    cases.push_back(c);
  }
  return cases;
}

// sweep.csv, sweep.json, the Bode data and plot, report.html: the same
// files from the same results, whichever engine ran the cases. Returns the
// sweep's exit code.
int writeSweepOutputs(const SweepSpec& spec, const std::vector<Case>& cases,
                      const std::vector<CaseResult>& results, const std::filesystem::path& dir) {
  nlohmann::json json;
  json["name"] = spec.name;
  json["sweep_file"] = spec.source.string();
  json["base"] = spec.base.string();
  json["swept_keys"] = spec.swept_keys;
  int worst = 0;
  for (std::size_t i = 0; i < results.size(); ++i) {
    nlohmann::json c;
    c["case"] = i;
    c["label"] = spec.cases[i].label;
    c["folder"] = (std::filesystem::path("cases") / cases[i].out.filename()).string();
    for (const auto& [k, v] : spec.cases[i].sets) c["parameters"][k] = v;
    c["exit_code"] = results[i].exit_code;
    if (results[i].summary.is_object()) {
      c["metrics"] = results[i].summary["metrics"];
      c["expectations"] = results[i].summary["expectations"];
    } else {
      c["error"] = results[i].log;
      std::cerr << "case " << i << " (" << spec.cases[i].label << ") failed:\n" << results[i].log;
    }
    const bool ran = results[i].exit_code == 0 || results[i].exit_code == 1;
    worst = std::max(worst, ran ? results[i].exit_code : 2);
    json["cases"].push_back(c);
  }
  json["bode"] = bodeData(spec, results, dir);
  writeSweepCsv(spec, results, dir / "sweep.csv");
  run::writeJson(json, dir / "sweep.json");
  writeSweepReport(spec, json, dir);
  return worst;
}

void printSweepOutcome(const std::filesystem::path& dir) {
  std::ifstream in(dir / "sweep.json");
  const nlohmann::json json = nlohmann::json::parse(in, nullptr, false);
  if (json.is_object()) {
    for (const auto& g : json["bode"]) {
      std::cout << "bode "
                << (g["group"].get<std::string>().empty() ? ""
                                                          : g["group"].get<std::string>() + ": ")
                << "-3 dB bandwidth " << g["bandwidth_3db_hz"].dump() << " Hz, phase lag there "
                << g["phase_lag_at_bandwidth_deg"].dump() << " deg\n";
    }
  }
  std::cout << "wrote " << dir.string() << "/sweep.csv and sweep.json\n";
}

// The folders a planned sweep's tasks write into after its folder exists,
// and the names of what they write there: each case's output folder, its
// result file and log (cases/); the plan, the array's task logs, the
// collecting job's log (cluster/). Anything else there is a user's.
const std::vector<OpenFolder> kTaskFolders = {
    {"cases/",
     {"[0-9]{3,}"},
     {"\\.[0-9]{3,}\\.result\\.json", "\\.\\.[0-9]{3,}\\.result\\.json\\.partial-[0-9]+",
      "\\.[0-9]{3,}\\.log"}},
    {"cluster/",
     {},
     {"plan\\.json", "\\.plan\\.json\\.partial-[0-9]+", "task-[0-9]+_[0-9]+\\.out",
      "rowsim-collect-[0-9]+\\.out"}}};

}  // namespace

int collectSweep(const std::filesystem::path& dir, bool quiet) {
  // Only into a folder rowsim made for the sweep (its marker), before
  // anything is written there.
  if (!OutputFolder::isComplete(dir)) {
    throw InputError(dir, std::string("not a rowsim sweep folder (no ") +
                              OutputFolder::markerName() + "): nothing to collect into");
  }
  const CasePlan plan = readCasePlan(dir);
  const SweepSpec spec = specFromJson(plan.about, planFile(dir));
  const std::vector<CaseResult> results = plannedResults(plan);
  const std::filesystem::path scratch = dir / ("cluster/.collect-" + std::to_string(::getpid()));
  // A folder of that name that rowsim did not just make is not its to fill
  // and remove.
  if (!std::filesystem::create_directory(scratch)) {
    throw InputError(scratch,
                     "exists already; rowsim collects into a scratch folder of its own "
                     "there: move it away first");
  }
  OutputFolder::writeStagingProof(scratch);
  const int worst = writeSweepOutputs(spec, plan.cases, results, scratch);
  std::vector<std::string> collected;  // the sweep's outputs, moved into the folder
  for (const auto& entry : std::filesystem::directory_iterator(scratch)) {
    if (entry.path().filename() == OutputFolder::stagingProofName()) continue;
    std::filesystem::rename(entry.path(), dir / entry.path().filename());
    collected.push_back(entry.path().filename().string());
  }
  std::filesystem::remove_all(scratch);
  for (const std::string& stranger : OutputFolder::seal(dir, collected)) {
    std::cerr << "collect: " << (dir / stranger).string()
              << " is not rowsim's: left where it is and out of the folder's marker (rowsim will "
                 "not replace this folder while it is there)\n";
  }
  if (!quiet) printSweepOutcome(dir);
  return worst;
}

namespace {

// The collecting job and, with --wait, the wait for both; the sweep's exit
// code, or 0 when the jobs were only submitted.
int followSubmission(const SweepRun& how, const CasePlan& plan, const std::filesystem::path& dir,
                     const std::string& array_job) {
  const std::string collect_job =
      submitAfter(array_job, {plan.rowsim.string(), "sweep", "--collect", dir.string(), "--quiet"},
                  plan, dir, how.engine.slurm, "rowsim-collect");
  std::cout << "slurm: job array " << array_job << " (" << plan.taskCount()
            << " tasks), collecting job " << collect_job << "\n";
  if (!how.wait) {
    std::cout << "follow with: squeue --jobs=" << array_job << "," << collect_job
              << "\nthe results appear in " << dir.string()
              << "; to collect them yourself: rowsim sweep --collect " << dir.string() << "\n";
    return 0;
  }
  waitForJobs({array_job, collect_job}, plan, how.quiet);
  if (!std::filesystem::exists(dir / "sweep.json")) {
    std::cerr << "slurm: the collecting job " << collect_job << " wrote no sweep.json (see "
              << (dir / "cluster").string() << "); collecting here\n";
    return collectSweep(dir, how.quiet);
  }
  const std::vector<CaseResult> results = plannedResults(plan);
  int worst = 0;
  for (std::size_t i = 0; i < results.size(); ++i) {
    const bool ran = results[i].exit_code == 0 || results[i].exit_code == 1;
    if (!ran) {
      std::cerr << "case " << i << " (" << plan.cases[i].label << ") failed:\n" << results[i].log;
    }
    worst = std::max(worst, ran ? results[i].exit_code : 2);
  }
  if (!how.quiet) printSweepOutcome(dir);
  return worst;
}

int submitSweep(const SweepSpec& spec, const std::filesystem::path& out, const SweepRun& how) {
  requireSlurmTools();
  OutputFolder folder(out, "sweep");
  writeSnapshotOfBase(spec, folder.staging());
  CasePlan plan = planCases(casesOf(spec, folder.target()), specToJson(spec));
  plan.folder = folder.target();
  writeCasePlan(plan, folder.staging());
  std::filesystem::create_directories(folder.staging() / "cases");
  folder.commit(kTaskFolders);
  const std::filesystem::path dir = folder.target();
  std::string array_job;
  try {
    array_job = submitTaskArray(plan, dir, {}, how.engine.slurm, "rowsim-" + spec.name);
  } catch (...) {
    // Nothing was submitted: the folder made for it would only mislead.
    std::error_code ec;
    std::filesystem::remove_all(dir, ec);
    throw;
  }
  return followSubmission(how, plan, dir, array_job);
}

}  // namespace

int resubmitFailedSweepCases(const std::filesystem::path& folder, const SweepRun& how) {
  requireSlurmTools();
  const std::filesystem::path dir = std::filesystem::absolute(folder).lexically_normal();
  const CasePlan plan = readCasePlan(dir);
  const std::vector<CaseResult> results = plannedResults(plan);
  std::vector<std::size_t> failed;
  for (std::size_t i = 0; i < results.size(); ++i) {
    if (results[i].exit_code != 0 && results[i].exit_code != 1) failed.push_back(i);
  }
  if (failed.empty()) {
    std::cout << "every case of " << dir.string() << " has its result: nothing to resubmit\n";
    return 0;
  }
  for (const std::size_t i : failed) {
    std::cout << "resubmitting case " << i << " (" << plan.cases[i].label << ")\n";
  }
  OutputFolder::reopen(dir, kTaskFolders);
  forgetResults(plan, failed);
  const std::string array_job =
      submitTaskArray(plan, dir, tasksOfCases(plan, failed), how.engine.slurm, "rowsim-resubmit");
  return followSubmission(how, plan, dir, array_job);
}

int runSweep(const SweepSpec& spec, const std::filesystem::path& out, const SweepRun& how) {
  if (how.engine.onSlurm()) return submitSweep(spec, out, how);
  OutputFolder folder(out, "sweep");
  writeSnapshotOfBase(spec, folder.staging());
  const std::vector<Case> cases = casesOf(spec, folder.staging());
  if (!how.quiet) {
    std::cerr << spec.name << ": " << cases.size() << " cases, " << how.engine.jobs
              << " at a time\n";
  }
  const std::vector<CaseResult> results =
      runCasesOn(how.engine, cases, folder.staging(), spec.name, how.quiet);
  const int worst = writeSweepOutputs(spec, cases, results, folder.staging());
  folder.commit();
  if (!how.quiet) printSweepOutcome(folder.target());
  return worst;
}

}  // namespace rowsim::app
