#pragma once
// The thesis's reference values that `rowsim validate` checks, read from
// scenarios/validation/thesis_references.yaml (the file explains each
// field). One row of the validation table per entry, in file order.

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "sim/metrics/bode.hpp"

namespace rowsim::app {

// How a row is evaluated (the file's `check`; its comments say what each
// asks of the runs).
enum class Check {
  kBand,                   // the metric's mean lies in the band
  kReport,                 // shown, not checked
  kIncreasing,             // the metric grows along `runs`
  kGreater,                // the second run's metric exceeds the first's
  kRatioBand,              // a ratio of two metrics lies in the band
  kBestGridPair,           // figure 6.5's best (N, D) pair
  kBandwidth,              // the -3 dB frequency of the Bode sweep
  kGainFalls,              // the gain falls with frequency
  kLagGrows,               // the phase lag grows with frequency
  kLagSteeperAbove,        // the lag grows faster above a corner
  kWiderDeadbandLagsMore,  // a wider dead band lags more
  kStaircaseBelow,         // the crank stops between reversals below a frequency
  kStaircaseFrom,          // ... from a frequency on
};
// The names the file writes, indexed by the enum's value.
inline const std::vector<std::string> kCheckNames{"band",
                                                  "report",
                                                  "increasing",
                                                  "greater",
                                                  "ratio_band",
                                                  "best_grid_pair",
                                                  "bandwidth",
                                                  "gain_falls",
                                                  "lag_grows",
                                                  "lag_steeper_above",
                                                  "wider_deadband_lags_more",
                                                  "staircase_below",
                                                  "staircase_from"};

// A row's verdict in the table.
enum class Verdict { kPass, kFail, kReport };
inline const char* name(Verdict v) {
  return v == Verdict::kPass ? "pass" : v == Verdict::kFail ? "FAIL" : "report";
}

struct ReferenceRow {
  std::string id;                  // stable name, e.g. "step_60mm.settling_time"
  std::string experiment;          // the table's first column
  std::string source;              // where the thesis gives it: "table 6.2", "figure 6.30"
  std::string quantity;            // the table's second column, with its unit
  Check check = Check::kReport;    // how it is evaluated
  std::string run;                 // the run key of a single-run check
  std::vector<std::string> runs;   // the run keys of a comparison, in order
  std::string metric;              // a name of sim/metrics/metric_table.hpp
  std::optional<double> thesis;    // the thesis's number, in the metric's unit
  std::string thesis_text;         // instead of a number
  std::string thesis_note;         // shown in brackets after the number
  std::optional<double> band_min;  // in the metric's unit
  std::optional<double> band_max;
  std::string band_text;  // a check that is not a range
  // Further numbers a check needs (corner_hz, ripple_db, ...), in their unit.
  std::map<std::string, double> parameters;

  // The thesis column: thesis_text, or the number (3 significant digits)
  // and its note.
  std::string thesisShown() const;
  // The band column: "[min, max]" or band_text.
  std::string bandShown() const;
  bool hasBand() const { return band_min && band_max; }
  // A parameter the check needs; throws naming the row when it is missing.
  double parameter(const std::string& name) const;
};

// A run the rows name: a scenario file and its overrides ("key=value").
struct ReferenceRun {
  std::string key;  // e.g. "step_60"
  std::filesystem::path scenario;
  std::vector<std::string> sets;
};

// The runs beyond the thesis: each target's reference run at faster travel.
struct BeyondRuns {
  int seeds_at_most = 0;  // of validate's seeds [-, >= 1]
  // The speeds as the file writes them ("2.0"), for the run keys and
  // tractor.speed_m_s [m/s, each in (0, 3.5]].
  std::vector<std::string> speeds_m_s;
  // Target name ("groove") and the run key it drives faster ("groove_1.5"),
  // in file order.
  std::vector<std::pair<std::string, std::string>> targets;

  // beyond_<target>_<speed>.
  static std::string runKey(const std::string& target, const std::string& speed_m_s) {
    return "beyond_" + target + "_" + speed_m_s;
  }
};

// Chapter 2's requirements.
struct Requirements {
  std::string speed_m_s;            // travel they are for, one of BeyondRuns::speeds_m_s [m/s]
  std::string actuator_speed_text;  // the actuator speed asked for, the thesis column
  double tracking_band_lo_hz = 0;   // lateral variation to track, from [Hz, > 0]
  double tracking_band_hi_hz = 0;   // to [Hz, > tracking_band_lo_hz]
};

struct ThesisReferences {
  std::vector<ReferenceRun> runs;
  std::filesystem::path step_grid;           // figure 6.5's sweep file
  std::filesystem::path frequency_response;  // table 6.1's sweep file
  BeyondRuns beyond;
  Requirements requirements;
  std::vector<ReferenceRow> rows;
};

// Paths in the file are relative to its parent folder (scenarios/). Throws
// InputError naming the file and row on a missing or malformed field.
ThesisReferences loadReferences(const std::filesystem::path& file);

// The row with this id; throws std::out_of_range naming it when none.
const ReferenceRow& referenceRow(const std::vector<ReferenceRow>& rows, const std::string& id);

// The shipped reference file, scenarios/validation/thesis_references.yaml.
std::filesystem::path thesisReferencesFile();

// Figure 6.30's reading (rows bode.bandwidth, bode.gain_at_bandwidth,
// bode.phase_lag_at_bandwidth) as one Bode point, and its legend label.
struct ThesisBodePoint {
  metrics::BodePoint point;
  std::string label;  // "thesis (figure 6.30): -3 dB at 0.25 Hz, 56 deg"
};
ThesisBodePoint thesisBodePoint(const std::vector<ReferenceRow>& rows);

// 3 significant digits, as the validation table shows numbers.
std::string shortNumber(double value, int significant_digits = 3);

}  // namespace rowsim::app
