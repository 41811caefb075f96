// The shipped scenarios' `expect` blocks against the thesis reference file
// (scenarios/validation/thesis_references.yaml). Where a scenario is a
// reference run (no overrides) and both bound the same metric, they must
// agree:
// - a row with a thesis number: the scenario's bound is at the band's limit
//   as the validation table shows it (3 significant digits) or beyond it.
//   One seed scatters more than validate's mean over seeds, so a scenario
//   may be looser, never tighter;
// - a row with only a thesis text ("<= about 37"): the scenario's range and
//   the band overlap.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>

#include "sim/app/validation_references.hpp"
#include "sim/core/input_error.hpp"
#include "sim/scenario/load.hpp"

namespace rowsim::app {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The band limit as the table shows it.
double shown(double limit) { return std::stod(shortNumber(limit)); }

TEST(ThesisReferences, EveryRowNamesAKnownCheckRunAndMetric) {
  const ThesisReferences refs = loadReferences(thesisReferencesFile());
  EXPECT_GT(refs.rows.size(), 40u);
  for (const ReferenceRow& row : refs.rows) {
    if (row.check == Check::kBand) {
      EXPECT_TRUE(row.hasBand()) << row.id;
    }
    if (row.check == Check::kBand || row.check == Check::kReport) {
      EXPECT_FALSE(row.run.empty()) << row.id;
      EXPECT_FALSE(row.metric.empty()) << row.id;
    }
  }
  EXPECT_TRUE(std::filesystem::exists(refs.step_grid));
  EXPECT_TRUE(std::filesystem::exists(refs.frequency_response));
}

TEST(ThesisReferences, AnUnknownCheckIsNamedWithTheRowAndTheKnownOnes) {
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() / "rowsim_references_unknown_check.yaml";
  std::ofstream(file) << "step_grid: indoor/step_grid.yaml\nfrequency_response: "
                         "indoor/frequency_response.yaml\nruns: []\nrows:\n  - {id: a.b, "
                         "experiment: e, source: s, quantity: q, "
                         "check: median, thesis: 1}\n";
  try {
    loadReferences(file);
    ADD_FAILURE() << "an unknown check was read";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("unknown check 'median'"), std::string::npos) << message;
    EXPECT_NE(message.find("band, report, increasing"), std::string::npos) << message;
  }
  std::filesystem::remove(file);
}

TEST(ThesisReferences, ShippedExpectBoundsAgreeWithTheBands) {
  const ThesisReferences refs = loadReferences(thesisReferencesFile());
  int compared = 0;
  for (const ReferenceRun& run : refs.runs) {
    if (!run.sets.empty()) continue;  // an override: the scenario's expect is not this run's
    const scenario::Scenario s = scenario::loadScenario(run.scenario);
    for (const ReferenceRow& row : refs.rows) {
      if (row.check != Check::kBand || row.run != run.key) continue;
      const auto bound = s.expect.find(row.metric);
      if (bound == s.expect.end()) continue;
      ++compared;
      const double lo = bound->second.min.value_or(-kInf);
      const double hi = bound->second.max.value_or(kInf);
      const std::string what = run.scenario.string() + " expect." + row.metric + " against " +
                               row.id + " " + row.bandShown();
      if (row.thesis) {
        EXPECT_LE(lo, shown(*row.band_min)) << what;
        EXPECT_GE(hi, shown(*row.band_max)) << what;
      } else {
        EXPECT_TRUE(lo <= *row.band_max && hi >= *row.band_min) << what;
      }
    }
  }
  EXPECT_GE(compared, 20) << "the scenarios lost their expect blocks";
}

}  // namespace
}  // namespace rowsim::app
