#pragma once
// One run from a scenario to a complete output folder: simulate, measure,
// check the expectations, write the files (and, when asked, the renders and
// the report), then move the folder into place.

#include <filesystem>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "sim/app/pipeline/expectations.hpp"
#include "sim/run/lateral_spectra.hpp"
#include "sim/run/run_observer.hpp"
#include "sim/run/simulation.hpp"
#include "sim/scenario/scenario.hpp"

namespace rowsim::app {

// The threads a run uses unless told: 2 (the laser's rays on the second)
// where this process may run on two CPUs or more, else 1.
int defaultRunThreads();

struct RunOptions {
  bool quiet = false;  // no progress line, no summary table
  int threads = 1;     // threads the run may use (run::Simulation) [-, >= 1]
  bool report = true;  // plots and report.html
  // The CSVs (trace, faces, stations, psd); false: summary.json alone, for
  // a study's case whose study reads only its summary.
  bool tables = true;
  // The controller, in place of the scenario's (empty: the scenario's).
  run::ControllerFactory controller;
  // Called after every step, e.g. to let a signal arrive in a host
  // program (Python's KeyboardInterrupt); it may throw to end the run.
  std::function<void()> after_step;
  // Makes the observers for a run writing into the staging folder
  // (rendering); empty when not rendering.
  std::function<std::vector<std::unique_ptr<run::RunObserver>>(const run::Simulation&,
                                                               const std::filesystem::path&)>
      observers;
  // Writes the plots and report.html into the staging folder.
  std::function<void(const run::Simulation&, const nlohmann::json& summary,
                     const std::filesystem::path&)>
      write_report;
};

// A finished simulation and what summary.json holds of it; nothing written.
struct SimulatedRun {
  std::unique_ptr<run::Simulation> sim;
  std::optional<run::LateralSpectra> spectra;  // a field run's (psd.csv)
  nlohmann::json summary;                      // what summary.json holds
  std::vector<ExpectationFailure> failed;      // expectations that did not hold
};

struct RunOutcome {
  nlohmann::json summary;                  // what summary.json holds
  std::vector<ExpectationFailure> failed;  // expectations that did not hold
  std::filesystem::path folder;            // the complete output folder
};

// Simulates `s` to its end and measures it. `staging`: the folder the
// observers (rendering) write into; empty for a run without observers.
SimulatedRun simulateRun(const scenario::Scenario& s, const RunOptions& options,
                         const std::filesystem::path& staging = {});

// The run's files (trace, faces, stations, psd unless options.tables is
// false, the report when asked, and summary.json last) into `dir`.
void writeRunFiles(const SimulatedRun& run, const std::filesystem::path& dir,
                   const RunOptions& options);

// simulateRun and writeRunFiles into a staging folder that becomes out_dir
// once complete (OutputFolder's rules). `kept`: when given, receives the
// simulation and its summary.
RunOutcome executeRun(const scenario::Scenario& s, const std::filesystem::path& out_dir,
                      const RunOptions& options, SimulatedRun* kept = nullptr);

}  // namespace rowsim::app
