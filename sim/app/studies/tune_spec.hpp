#pragma once
// Tune files: which controller keys to search, over which scenarios, for
// which objective, within which budget of runs (`rowsim tune`).
//
//   name: soybean_controller
//   scenarios: [../field/soybean_0.5.yaml, ../field/soybean_1.0.yaml]  # relative to this file
//   set: {tractor.run_length_m: 20}          # overrides for every run (optional)
//   parameters:                              # the keys searched, each within its range
//     controller.moving_average: {kind: integer, min: 1, max: 7}
//     controller.deadband_mm: {kind: real, min: 0, max: 30}
//   objective: {implement_rms_mm: 1.0, implement_max_mm: 0.25}   # weighted sum of metric means
//   constraints:                             # on each scenario's mean over the seeds (optional)
//     valve_saturated_fraction: {max: 0.2}
//   seeds: 3             # seeds 1..K per scenario for every candidate (common random numbers)
//   holdout_seeds: 5     # fresh seeds K+1..K+H for the best candidate and the base
//   budget: 900          # runs the search may spend (candidates x scenarios x seeds)
//   method: sbplx        # NLopt's: sbplx (default), bobyqa, neldermead, cobyla, direct
//   penalty: 100         # added per unit of relative constraint violation
//
// Every key, range and metric is checked before any run.

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace rowsim::app {

struct TuneParameter {
  std::string key;       // a numeric scenario key
  bool integer = false;  // searched on its integers (a grid), else continuously
  double min = 0.0;      // in the key's unit, within its schema range
  double max = 0.0;
};

struct TuneTerm {
  std::string metric;  // a metric every scenario reports
  double weight = 1.0;
};

struct TuneConstraint {
  std::string metric;
  std::optional<double> min;  // on each scenario's mean over the seeds
  std::optional<double> max;
};

struct TuneSpec {
  std::string name;
  std::filesystem::path source;                           // the tune file [absolute]
  std::vector<std::filesystem::path> scenarios;           // [absolute]
  std::vector<std::pair<std::string, std::string>> sets;  // common overrides: key, text
  std::vector<TuneParameter> parameters;
  std::vector<TuneTerm> objective;
  std::vector<TuneConstraint> constraints;
  int seeds = 3;
  int holdout_seeds = 5;
  std::size_t budget_runs = 300;
  std::string method = "sbplx";
  double penalty = 100.0;

  // Runs one candidate costs: scenarios x seeds.
  std::size_t runsPerCandidate() const {
    return scenarios.size() * static_cast<std::size_t>(seeds);
  }
};

// Throws InputError naming the file, line and key. Its keys:
// tuneFileKeysMarkdown().
TuneSpec loadTune(const std::filesystem::path& file);

// A tune file's top-level keys as a Markdown table (`rowsim keys tune`).
std::string tuneFileKeysMarkdown();

}  // namespace rowsim::app
