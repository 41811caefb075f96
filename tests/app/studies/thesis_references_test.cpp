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
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "sim/app/studies/validation_references.hpp"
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

// A reference file's sections other than its rows, with one run `r`; the
// beyond and requirements sections as given.
std::string sections(const std::string& beyond, const std::string& requirements) {
  return "step_grid: indoor/step_grid.yaml\nfrequency_response: indoor/frequency_response.yaml\n"
         "runs: {r: {scenario: indoor/step_60mm.yaml}}\nbeyond: " +
         beyond + "\nrequirements: " + requirements + "\n";
}
const std::string kBeyond = "{seeds_at_most: 2, speeds_m_s: [2.0, 2.5], targets: {groove: r}}";
const std::string kRequirements =
    "{speed_m_s: 2.0, actuator_speed_text: t, tracking_band_hz: [0.12, 0.18]}";
const std::string kOneRow =
    "rows:\n  - {id: a.b, experiment: e, source: s, quantity: q, check: report, thesis: 1}\n";

// loadReferences' InputError message for this file text; "" if it loads.
// The file is named for this process: ctest runs each test as its own.
std::string loadError(const std::string& text) {
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() /
      ("rowsim_references_test_" + std::to_string(::getpid()) + ".yaml");
  std::ofstream(file) << text;
  std::string message;
  try {
    loadReferences(file);
  } catch (const InputError& e) {
    message = e.what();
  }
  std::filesystem::remove(file);
  return message;
}

TEST(ThesisReferences, AnUnknownCheckIsNamedWithTheRowAndTheKnownOnes) {
  const std::string message =
      loadError(sections(kBeyond, kRequirements) +
                "rows:\n  - {id: a.b, experiment: e, source: s, quantity: q, check: median, "
                "thesis: 1}\n");
  EXPECT_NE(message.find("unknown check 'median'"), std::string::npos) << message;
  EXPECT_NE(message.find("band, report, increasing"), std::string::npos) << message;
}

// The runs beyond the thesis and chapter 2's requirements are the file's,
// not validate's code: the shipped ones are the 1.5 m/s runs at 2.0, 2.5
// and 3.0 m/s, three seeds at most, the requirements at 2.0 m/s over
// 0.12-0.18 Hz.
TEST(ThesisReferences, TheRunsBeyondTheThesisAndTheRequirementsAreTheFiles) {
  const ThesisReferences refs = loadReferences(thesisReferencesFile());
  EXPECT_EQ(refs.beyond.seeds_at_most, 3);
  EXPECT_EQ(refs.beyond.speeds_m_s, (std::vector<std::string>{"2.0", "2.5", "3.0"}));
  ASSERT_EQ(refs.beyond.targets.size(), 2u);
  EXPECT_EQ(refs.beyond.targets[0], (std::pair<std::string, std::string>{"groove", "groove_1.5"}));
  EXPECT_EQ(refs.beyond.targets[1],
            (std::pair<std::string, std::string>{"soybean", "soybean_1.5"}));
  EXPECT_EQ(BeyondRuns::runKey("groove", "2.0"), "beyond_groove_2.0");
  EXPECT_EQ(refs.requirements.speed_m_s, "2.0");
  EXPECT_DOUBLE_EQ(refs.requirements.tracking_band_lo_hz, 0.12);
  EXPECT_DOUBLE_EQ(refs.requirements.tracking_band_hi_hz, 0.18);
  EXPECT_EQ(loadError(sections(kBeyond, kRequirements) + kOneRow), "");
}

TEST(ThesisReferences, ABadBeyondOrRequirementsSectionIsNamedWithWhatIsExpected) {
  struct Case {
    std::string beyond, requirements, expected;
  };
  const std::vector<Case> cases = {
      {"{seeds_at_most: 2, speeds_m_s: [2.0], targets: {groove: nowhere}}", kRequirements,
       "beyond.targets.groove: 'nowhere' is not one of runs"},
      {"{seeds_at_most: 0, speeds_m_s: [2.0], targets: {groove: r}}", kRequirements,
       "beyond.seeds_at_most: expected a whole number of seeds, at least 1"},
      {"{seeds_at_most: 2, speeds_m_s: [9], targets: {groove: r}}", kRequirements,
       "beyond.speeds_m_s: expected speeds in (0, 3.5] m/s"},
      {"{seeds_at_most: 2, targets: {groove: r}}", kRequirements, "beyond: missing speeds_m_s"},
      {kBeyond, "{speed_m_s: 3.0, actuator_speed_text: t, tracking_band_hz: [0.12, 0.18]}",
       "requirements.speed_m_s: expected one of beyond.speeds_m_s"},
      {kBeyond, "{speed_m_s: 2.0, actuator_speed_text: t, tracking_band_hz: [0.18, 0.12]}",
       "requirements.tracking_band_hz: expected [from, to] Hz with 0 < from < to"},
  };
  for (const Case& c : cases) {
    const std::string message = loadError(sections(c.beyond, c.requirements) + kOneRow);
    EXPECT_NE(message.find(c.expected), std::string::npos) << message;
    EXPECT_NE(message.find("rowsim_references_test_"), std::string::npos) << message;
  }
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
