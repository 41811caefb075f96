#include "sim/app/pipeline/run_pipeline.hpp"

#include <algorithm>
#include <chrono>
#include <functional>

#include "sim/app/files/output_folder.hpp"
#include "sim/app/files/version.hpp"
#include "sim/app/pipeline/progress.hpp"
#include "sim/app/pipeline/watched_run.hpp"
#include "sim/metrics/metric_table.hpp"
#include "sim/os/cpu_count.hpp"
#include "sim/os/fault_report.hpp"
#include "sim/os/interrupt.hpp"
#include "sim/os/malloc_tunables.hpp"
#include "sim/run/outputs.hpp"
#include "sim/scenario/load.hpp"

namespace rowsim::app {

namespace metric = metrics::metric;

int defaultRunThreads() { return std::min(cpusAvailable(), 2); }

SimulatedRun simulateRun(const scenario::Scenario& s, const RunOptions& options,
                         const std::filesystem::path& staging) {
  SimulatedRun result;
  // Observers draw the run: a field keeps their view ahead.
  result.sim = std::make_unique<run::Simulation>(
      s, options.threads, options.controller,
      options.observers ? run::SceneryViewer::kRenderer : run::SceneryViewer::kPhysics);
  run::Simulation& sim = *result.sim;
  std::vector<std::unique_ptr<run::RunObserver>> observers;
  if (options.observers) observers = options.observers(sim, staging);

  // A rendered run takes minutes: its progress also goes to logs.
  const Progress::Mode mode = options.quiet       ? Progress::Mode::kQuiet
                              : observers.empty() ? Progress::Mode::kTerminal
                                                  : Progress::Mode::kLogged;
  Progress progress(s.name, mode);
  // The recorder's frame count, asked for only when a progress line is written.
  std::function<std::string()> note;
  if (!observers.empty()) note = [&observers] { return observers.front()->progressNote(); };
  const auto start = std::chrono::steady_clock::now();
  double observed_s = 0;  // wall time spent in observers (rendering), not in the simulation
  while (!sim.finished()) {
    throwIfInterrupted();
    sim.step();
    if (options.after_step) options.after_step();
    if (!observers.empty()) {
      const auto before = std::chrono::steady_clock::now();
      for (auto& o : observers) o->afterStep(sim);
      observed_s +=
          std::chrono::duration<double>(std::chrono::steady_clock::now() - before).count();
    }
    progress.update(sim.progress(), sim.time_s(), note);
  }
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() - observed_s;
  progress.finish();
  const auto finishing = std::chrono::steady_clock::now();
  for (auto& o : observers) o->finish(sim);
  observed_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - finishing).count();

  nlohmann::json metrics = sim.metrics();
  metrics[metric::kWallTime.name] = wall_s;
  metrics[metric::kRealTimeFactor.name] = wall_s > 0 ? sim.time_s() / wall_s : 0.0;
  if (!observers.empty()) metrics[metric::kRenderTime.name] = observed_s;

  result.failed = checkExpectations(s, metrics);
  nlohmann::json& summary = result.summary;
  summary["rowsim_version"] = rowsimVersion();
  summary["scenario"] = scenario::scenarioToJson(s);
  summary["scenario_file"] =
      s.source.empty() ? std::string("(built-in default)") : s.source.string();
  summary["seed"] = s.sim.seed;
  summary["threads"] = options.threads;
  summary["malloc_tunables"] = mallocTunablesInEffect();
  summary["controller"] = sim.controllerSummary();
  summary["metrics"] = metrics;
  nlohmann::json sentences = nlohmann::json::array();
  nlohmann::json failures = nlohmann::json::array();
  for (const ExpectationFailure& f : result.failed) {
    sentences.push_back(f.sentence());
    failures.push_back(f.toJson());
  }
  summary["expectations"] = {
      {"passed", result.failed.empty()}, {"failed", sentences}, {"failures", failures}};
  result.spectra = run::lateralSpectra(sim);
  if (result.spectra) summary["lateral_psd"] = run::spectraSummary(*result.spectra);
  return result;
}

void writeRunFiles(const SimulatedRun& run, const std::filesystem::path& dir,
                   const RunOptions& options) {
  const run::Simulation& sim = *run.sim;
  if (options.tables) {
    run::writeTraceCsv(sim, dir / "trace.csv");
    run::writeFacesCsv(sim, dir / "faces.csv");
    if (const auto* stations = sim.stage().stations()) {
      run::writeStationsCsv(*stations, dir / "stations.csv");
    }
    if (run.spectra) run::writePsdCsv(*run.spectra, dir / "psd.csv");
  }
  if (options.report && options.write_report) options.write_report(sim, run.summary, dir);
  run::writeJson(run.summary, dir / "summary.json");
}

RunOutcome executeRun(const scenario::Scenario& s, const std::filesystem::path& out_dir,
                      const RunOptions& options, SimulatedRun* kept) {
  OutputFolder folder(out_dir, "run");
  PendingResults pending("run " + s.name);
  SimulatedRun run = simulateRun(s, options, folder.staging());
  writeRunFiles(run, folder.staging(), options);
  throwIfInterrupted();  // a signal during the report: still nothing complete
  folder.commit();
  pending.written();
  reportCommitted(run.failed.empty() ? 0 : 1);
  RunOutcome outcome{run.summary, run.failed, folder.target()};
  if (kept != nullptr) *kept = std::move(run);
  return outcome;
}

}  // namespace rowsim::app
