#include "sim/app/studies/validation_study.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>

#include "render/reports/plot/figure_writer.hpp"
#include "render/reports/plot/thesis_figures.hpp"
#include "sim/app/engines/case_runner.hpp"
#include "sim/app/files/output_folder.hpp"
#include "sim/app/files/version.hpp"
#include "sim/app/pipeline/run_pipeline.hpp"
#include "sim/app/studies/sweep.hpp"
#include "sim/app/studies/validation_references.hpp"
#include "sim/metrics/bode.hpp"
#include "sim/metrics/metric_table.hpp"
#include "sim/metrics/series.hpp"
#include "sim/run/outputs.hpp"
#include "sim/run/part_params.hpp"
#include "sim/scenario/load.hpp"
#include "sim/scenario/scenario.hpp"

namespace rowsim::app {
namespace {

namespace metric = metrics::metric;

std::string numberText(double v, int precision = 3) { return shortNumber(v, precision); }

// One line of the table: a measured quantity against the thesis.
struct Row {
  std::string id;  // the reference row's, scenarios/validation/thesis_references.yaml
  std::string experiment;
  std::string quantity;
  std::string thesis;
  std::string rowsim;
  std::string band;
  Verdict verdict = Verdict::kReport;  // kReport: no band
};

class Validation {
 public:
  Validation(const ValidationRun& request, const std::filesystem::path& dir)
      : request_(request), dir_(dir) {}

  // K seeds of one scenario with overrides, under runs/<key>/<seed>.
  // plotted: validate shows its plot (copyPlots), so its first seed writes
  // its plots, report.html and CSVs; the other runs write their summary.json
  // alone (all the table reads of them), or with all_files their CSVs too.
  void add(const std::string& key, const std::filesystem::path& scenario,
           std::vector<std::string> sets, int seeds, bool plotted = false) {
    for (int seed = 1; seed <= seeds; ++seed) {
      std::vector<std::string> case_sets = request_.sets;
      case_sets.insert(case_sets.end(), sets.begin(), sets.end());
      Case c{key + "#" + std::to_string(seed), scenario, case_sets,
             dir_ / "runs" / key / std::to_string(seed)};
      c.sets.push_back("sim.seed=" + std::to_string(seed));
      c.report = plotted && seed == 1;
      c.summary_only = !c.report && !request_.all_files;
      by_key_[key].push_back(cases_.size());
      cases_.push_back(c);
    }
  }

  void run() {
    results_ = runCasesOn(request_.engine, cases_, dir_, "rowsim-validate", request_.quiet);
  }

  // The metric over the seeds of `key` (runs that failed or lack it are skipped).
  std::vector<double> values(const std::string& key, const std::string& metric) const {
    std::vector<double> out;
    const auto it = by_key_.find(key);
    if (it == by_key_.end()) return out;
    for (const std::size_t i : it->second) {
      const nlohmann::json& s = results_[i].summary;
      if (s.is_object() && s["metrics"].contains(metric) && s["metrics"][metric].is_number()) {
        out.push_back(s["metrics"][metric].get<double>());
      }
    }
    return out;
  }
  double mean(const std::string& key, const std::string& metric) const {
    const auto v = values(key, metric);
    return v.empty() ? std::nan("") : metrics::spread(v).mean;
  }
  std::string meanSpread(const std::string& key, const std::string& metric,
                         double scale = 1.0) const {
    const auto v = values(key, metric);
    if (v.empty()) return "not measured";
    const metrics::Spread s = metrics::spread(v);
    return numberText(s.mean * scale) + " ± " + numberText(s.stddev * scale, 2) +
           " (n=" + std::to_string(s.count) + ")";
  }
  std::filesystem::path firstRun(const std::string& key) const { return dir_ / "runs" / key / "1"; }

  // The scenario the runs of `key` ran: their file with their overrides
  // (validate's --set among them), as `rowsim run` builds it.
  scenario::Scenario scenarioOf(const std::string& key) const {
    const Case& c = cases_.at(by_key_.at(key).front());
    scenario::Scenario s = scenario::loadScenario(c.scenario);
    for (const std::string& set : c.sets) scenario::applyOverride(s, set, "--set " + set);
    return s;
  }

  // A reference row's verdict, with what rowsim measured as shown.
  void add(const ReferenceRow& ref, const std::string& rowsim, bool pass) {
    rows_.push_back({ref.id, ref.experiment, ref.quantity, ref.thesisShown(), rowsim,
                     ref.bandShown(), pass ? Verdict::kPass : Verdict::kFail});
  }
  void report(const ReferenceRow& ref, const std::string& rowsim) {
    rows_.push_back(
        {ref.id, ref.experiment, ref.quantity, ref.thesisShown(), rowsim, "—", Verdict::kReport});
  }
  const std::vector<Row>& rows() const { return rows_; }
  std::vector<std::string> extra_markdown;  // further tables (Bode, figure 6.5 grid, beyond)
  std::vector<std::string> plots;           // under plots/

  bool anyFailed() const {
    bool failed = std::any_of(rows_.begin(), rows_.end(),
                              [](const Row& r) { return r.verdict == Verdict::kFail; });
    for (const CaseResult& r : results_) failed = failed || r.exit_code > 1;
    return failed;
  }
  const std::vector<CaseResult>& results() const { return results_; }
  const std::vector<Case>& cases() const { return cases_; }
  void copyPlot(const std::filesystem::path& from, const std::string& name) {
    std::error_code ec;
    std::filesystem::create_directories(dir_ / "plots");
    std::filesystem::copy_file(from, dir_ / "plots" / name,
                               std::filesystem::copy_options::overwrite_existing, ec);
    if (!ec) plots.push_back(name);
  }
  const std::filesystem::path& dir() const { return dir_; }

 private:
  ValidationRun request_;
  std::filesystem::path dir_;
  std::vector<Case> cases_;
  std::map<std::string, std::vector<std::size_t>> by_key_;
  std::vector<CaseResult> results_;
  std::vector<Row> rows_;
};

// The values of one swept key over a sweep's cases, in first-seen order.
std::vector<std::string> sweptValues(const SweepSpec& sweep, const std::string& key) {
  std::vector<std::string> values;
  for (const SweepCase& c : sweep.cases) {
    for (const auto& [k, value] : c.sets) {
      if (k == key && std::find(values.begin(), values.end(), value) == values.end()) {
        values.push_back(value);
      }
    }
  }
  return values;
}

std::string setOf(const SweepCase& c, const std::string& key) {
  for (const auto& [k, value] : c.sets) {
    if (k == key) return value;
  }
  throw std::out_of_range("sweep case " + c.label + " does not set " + key);
}

std::vector<std::string> caseSets(const SweepCase& c) {
  std::vector<std::string> sets;
  for (const auto& [key, value] : c.sets) sets.push_back(key + "=" + value);
  return sets;
}

// Figure 6.5's N x D grid and table 6.1's frequencies, as the sweep files give them.
struct Grids {
  SweepSpec step_grid;
  SweepSpec frequency_response;
  std::vector<std::string> moving_averages;  // N, as written
  std::vector<std::string> deadbands_mm;     // D of the step grid, as written
  std::vector<std::string> steps_mm;         // step distances, as written
  std::vector<int> crank_deadbands_mm;       // D of the crank runs; the first is the reference
  std::vector<double> frequencies_hz;
};

Grids loadGrids(const ThesisReferences& refs) {
  Grids g{loadSweep(refs.step_grid), loadSweep(refs.frequency_response), {}, {}, {}, {}, {}};
  g.moving_averages = sweptValues(g.step_grid, "controller.moving_average");
  g.deadbands_mm = sweptValues(g.step_grid, "controller.deadband_mm");
  g.steps_mm = sweptValues(g.step_grid, "rig.step_mm");
  for (const auto& d : sweptValues(g.frequency_response, "controller.deadband_mm")) {
    g.crank_deadbands_mm.push_back(std::stoi(d));
  }
  for (const auto& f : sweptValues(g.frequency_response, "rig.frequency_hz")) {
    g.frequencies_hz.push_back(std::stod(f));
  }
  return g;
}

std::string gridKey(const std::string& n, const std::string& d, const std::string& step) {
  return "grid_N" + n + "_D" + d + "_" + step;
}
std::string crankKey(int deadband_mm, double frequency_hz) {
  return "crank_D" + std::to_string(deadband_mm) + "_" + numberText(frequency_hz);
}

void addExperiments(Validation& v, const ValidationRun& r, const ThesisReferences& refs,
                    const Grids& grids) {
  const int K = r.seeds;
  const int big_grid_seeds = std::min(K, 3);  // the 36-case grid: at most three seeds
  for (const ReferenceRun& run : refs.runs) {
    v.add(run.key, run.scenario, run.sets, K, run.sets.empty());
  }
  for (const SweepCase& c : grids.step_grid.cases) {
    const std::string key = gridKey(setOf(c, "controller.moving_average"),
                                    setOf(c, "controller.deadband_mm"), setOf(c, "rig.step_mm"));
    v.add(key, grids.step_grid.base, caseSets(c), big_grid_seeds);
  }
  for (const SweepCase& c : grids.frequency_response.cases) {
    const std::string key = crankKey(std::stoi(setOf(c, "controller.deadband_mm")),
                                     std::stod(setOf(c, "rig.frequency_hz")));
    v.add(key, grids.frequency_response.base, caseSets(c), K);
  }
  if (!r.no_beyond) {
    const BeyondRuns& beyond = refs.beyond;
    for (const std::string& speed : beyond.speeds_m_s) {
      for (const auto& target : beyond.targets) {
        // The file's reader made sure the run exists.
        const std::string& reference = target.second;
        const ReferenceRun& run =
            *std::find_if(refs.runs.begin(), refs.runs.end(),
                          [&reference](const ReferenceRun& r) { return r.key == reference; });
        std::vector<std::string> sets = run.sets;
        sets.push_back("tractor.speed_m_s=" + speed);
        v.add(BeyondRuns::runKey(target.first, speed), run.scenario, sets,
              std::min(K, beyond.seeds_at_most));
      }
    }
  }
}

// The report plot `image` of each reference run that has one and no
// overrides, under the name of its scenario file (step_60mm.png).
void copyPlots(Validation& v, const ThesisReferences& refs, const std::string& image) {
  for (const ReferenceRun& run : refs.runs) {
    const std::filesystem::path from = v.firstRun(run.key) / image;
    if (run.sets.empty() && std::filesystem::exists(from)) {
      v.copyPlot(from, run.scenario.stem().string() + ".png");
    }
  }
}

// Figure 6.5's table; returns the best N-D pair ("N=3, D=10").
std::string gridTable(Validation& v, const Grids& g) {
  // One figure of merit for time and error together: the response time plus
  // the time the cylinder's slowest speed (at the valve's 1 V) needs to
  // cover the residual error, for the valve the grid ran with.
  const scenario::HydraulicsParams valve =
      v.scenarioOf(gridKey(g.moving_averages.front(), g.deadbands_mm.front(), g.steps_mm.front()))
          .hydraulics;
  const double slowest_mm_s = valve.speed_per_volt_mm_s * valve.v_min_v;
  std::ostringstream md;
  md << "### Figure 6.5 grid: response time (controller delay + dead time + settling) [s] / "
        "residual error [mm] / score = time + error / "
     << numberText(slowest_mm_s) << " mm/s [s], mean over the three steps\n\n| N \\ D |";
  for (const auto& d : g.deadbands_mm) md << " " << d << " mm |";
  md << "\n| --- |";
  for (std::size_t i = 0; i < g.deadbands_mm.size(); ++i) md << " --- |";
  md << "\n";
  double best = 1e9;
  std::string best_pair;
  for (const auto& n : g.moving_averages) {
    md << "| " << n << " |";
    for (const auto& d : g.deadbands_mm) {
      double time = 0, error = 0;
      std::size_t count = 0;
      for (const auto& step_mm : g.steps_mm) {
        const std::string key = gridKey(n, d, step_mm);
        const double t = v.mean(key, metric::kControllerDelay.name) +
                         v.mean(key, metric::kDeadTime.name) +
                         v.mean(key, metric::kSettlingTime.name);
        if (std::isfinite(t)) {
          time += t;
          error += v.mean(key, metric::kResidualError.name);
          ++count;
        }
      }
      if (count == 0) {
        md << " not settled |";
        continue;
      }
      time /= count;
      error /= count;
      const double score = time + error / slowest_mm_s;
      md << " " << numberText(time) << " / " << numberText(error, 2) << " / " << numberText(score)
         << " |";
      if (count == g.steps_mm.size() && score < best) {
        best = score;
        best_pair = "N=" + n + ", D=" + d;
      }
    }
    md << "\n";
  }
  v.extra_markdown.push_back(md.str());
  return best_pair;
}

// Table 6.1's table; returns the Bode points per crank dead band [mm].
std::map<int, std::vector<metrics::BodePoint>> frequencyTable(Validation& v, const Grids& g) {
  std::map<int, std::vector<metrics::BodePoint>> points;
  std::ostringstream md;
  md << "### Frequency response (table 6.1), mean over seeds\n\n| f [Hz] |";
  for (const int d : g.crank_deadbands_mm) {
    md << " gain D=" << d << " [dB] | lag D=" << d << " [deg] | stairs/cycle D=" << d << " |";
  }
  md << "\n| --- |";
  for (std::size_t i = 0; i < 3 * g.crank_deadbands_mm.size(); ++i) md << " --- |";
  md << "\n";
  for (const double f : g.frequencies_hz) {
    md << "| " << numberText(f) << " |";
    for (const int d : g.crank_deadbands_mm) {
      const std::string key = crankKey(d, f);
      const double gain = v.mean(key, metric::kGain.name);
      const double lag = v.mean(key, metric::kPhaseLag.name);
      md << " " << numberText(gain) << " | " << numberText(lag) << " | "
         << numberText(v.mean(key, metric::kStairsPerCycle.name)) << " |";
      if (std::isfinite(gain) && std::isfinite(lag)) points[d].push_back({f, gain, lag});
    }
    md << "\n";
  }
  v.extra_markdown.push_back(md.str());
  return points;
}

void bodePlot(Validation& v, const Grids& g,
              const std::map<int, std::vector<metrics::BodePoint>>& points,
              const ThesisReferences& refs) {
  std::vector<plot::BodeSeries> series;
  for (const int d : g.crank_deadbands_mm) {
    const auto it = points.find(d);
    if (it == points.end() || it->second.empty()) continue;
    series.push_back({"rowsim, D = " + std::to_string(d) + " mm", it->second,
                      metrics::bandwidth3dB(it->second)});
  }
  const ThesisBodePoint reading = thesisBodePoint(refs.rows);
  const plot::BodeSeries thesis{reading.label, {reading.point}, std::nullopt};
  std::filesystem::create_directories(v.dir() / "plots");
  plot::writeFigure(
      plot::bodeFigure("Frequency response: rowsim against the thesis", series, {thesis}),
      v.dir() / "plots" / "bode");
  v.plots.push_back("bode.png");
}

// What the checks need beyond the runs' means.
struct Measured {
  std::string best_grid_pair;
  std::vector<metrics::BodePoint> reference;  // Bode points of the first crank dead band
  std::vector<metrics::BodePoint> wider;      // of the last
  int reference_deadband_mm;
  std::vector<double> frequencies_hz;
};

bool inBand(const ReferenceRow& ref, double value) {
  return std::isfinite(value) && value >= *ref.band_min && value <= *ref.band_max;
}

double lagAt(const std::vector<metrics::BodePoint>& points, double f_hz) {
  for (const auto& p : points) {
    if (std::abs(p.frequency_hz - f_hz) < 1e-9) return p.phase_lag_deg;
  }
  return std::nan("");
}

// The frequency-response checks; false when the row's check is not one of them.
bool evaluateBode(Validation& v, const ReferenceRow& ref, const Measured& m) {
  const auto& p = m.reference;
  if (ref.check == Check::kBandwidth) {
    const metrics::Bandwidth bw = metrics::bandwidth3dB(p);
    double bandwidth = bw.bandwidth_3db_hz;
    std::string shown = numberText(bandwidth);
    if (bw.beyond_measured_range) {
      // Not reached within the thesis's frequencies: extend the last two
      // points' slope in log f to -3 dB.
      bandwidth = metrics::extrapolatedBandwidth3dB(p);
      shown = "> " + numberText(p.back().frequency_hz) + " (not reached; extrapolated " +
              numberText(bandwidth) + ")";
    }
    v.add(ref, shown, bw.found && inBand(ref, bandwidth));
  } else if (ref.check == Check::kGainFalls) {
    bool falls = true;
    for (std::size_t i = 1; i < p.size(); ++i) {
      // The dead band's ripple at low frequency [dB].
      falls = falls && p[i].gain_db < p[i - 1].gain_db + ref.parameter("ripple_db");
    }
    v.add(ref, falls ? "falls" : "does not fall", falls);
  } else if (ref.check == Check::kLagGrows) {
    bool grows = true;
    for (std::size_t i = 1; i < p.size(); ++i) {
      grows = grows && p[i].phase_lag_deg > p[i - 1].phase_lag_deg;
    }
    v.add(ref, grows ? "grows" : "does not grow", grows);
  } else if (ref.check == Check::kLagSteeperAbove) {
    // Lag slopes [deg/decade] below and above the corner frequency.
    const double corner_hz = ref.parameter("corner_hz");
    const double low_hz = m.frequencies_hz.front();
    const double high_hz = m.frequencies_hz.back();
    const double below = (lagAt(p, corner_hz) - lagAt(p, low_hz)) / std::log10(corner_hz / low_hz);
    const double above =
        (lagAt(p, high_hz) - lagAt(p, corner_hz)) / std::log10(high_hz / corner_hz);
    v.add(ref, numberText(below) + " below, " + numberText(above) + " above",
          above >= ref.parameter("steeper_factor") * below);
  } else if (ref.check == Check::kWiderDeadbandLagsMore) {
    double lag_reference = 0, lag_wider = 0;
    for (const auto& q : m.reference) lag_reference += q.phase_lag_deg / m.reference.size();
    for (const auto& q : m.wider) {
      lag_wider += q.phase_lag_deg / std::max<std::size_t>(m.wider.size(), 1);
    }
    v.add(ref, numberText(lag_wider) + " vs " + numberText(lag_reference),
          lag_wider > lag_reference);
  } else if (ref.check == Check::kStaircaseBelow || ref.check == Check::kStaircaseFrom) {
    // Stops per cycle beyond the two reversals mean a staircase.
    const bool below = ref.check == Check::kStaircaseBelow;
    const double limit_hz = ref.parameter(below ? "below_hz" : "from_hz");
    const double reversals = ref.parameter("stairs_per_cycle");
    bool pass = true;
    std::string text;
    for (const double f : m.frequencies_hz) {
      const bool in_range = below ? f < limit_hz - 1e-9 : f >= limit_hz - 1e-9;
      if (!in_range) continue;
      const double s = v.mean(crankKey(m.reference_deadband_mm, f), metric::kStairsPerCycle.name);
      pass = pass && (below ? s > reversals : s <= reversals);
      text += numberText(s, 2) + " ";
    }
    v.add(ref, text, pass);
  } else {
    return false;
  }
  return true;
}

// One row of the reference file, evaluated as its `check` says.
void evaluate(Validation& v, const ReferenceRow& ref, const Measured& m) {
  if (ref.check == Check::kBand) {
    v.add(ref, v.meanSpread(ref.run, ref.metric), inBand(ref, v.mean(ref.run, ref.metric)));
  } else if (ref.check == Check::kReport) {
    v.report(ref, v.meanSpread(ref.run, ref.metric));
  } else if (ref.check == Check::kIncreasing) {
    std::string shown;
    bool rising = true;
    double previous = -INFINITY;
    for (const std::string& run : ref.runs) {
      const double x = v.mean(run, ref.metric);
      shown += (shown.empty() ? "" : " < ") + numberText(x);
      rising = rising && x > previous;
      previous = x;
    }
    v.add(ref, shown, rising);
  } else if (ref.check == Check::kGreater) {
    const double low = v.mean(ref.runs.at(0), ref.metric);
    const double high = v.mean(ref.runs.at(1), ref.metric);
    v.add(ref, numberText(low) + " -> " + numberText(high), high > low);
  } else if (ref.check == Check::kRatioBand) {
    const double ratio = v.mean(ref.runs.at(1), ref.metric) / v.mean(ref.runs.at(0), ref.metric);
    v.add(ref, numberText(ratio), ratio >= *ref.band_min && ratio <= *ref.band_max);
  } else if (ref.check == Check::kBestGridPair) {
    const std::string expected = "N=" + numberText(ref.parameter("moving_average")) +
                                 ", D=" + numberText(ref.parameter("deadband_mm"));
    v.add(ref, m.best_grid_pair, m.best_grid_pair == expected);
  } else if (m.reference.size() < 3) {
    v.add(ref, "missing Bode data", false);
  } else if (!evaluateBode(v, ref, m)) {
    throw std::invalid_argument("thesis reference " + ref.id + ": check '" +
                                kCheckNames[static_cast<std::size_t>(ref.check)] +
                                "' has no evaluation");
  }
}

// The reference runs driven faster. reaction_s: the thesis's controller
// delay plus dead time [s], the travel before the implement moves.
void beyondRows(Validation& v, const BeyondRuns& beyond, double reaction_s) {
  const scenario::Scenario& first = v.scenarioOf(beyond.targets.front().second);
  std::ostringstream md;
  md << "### Beyond the thesis: faster travel (weave of the " << numberText(first.tractor.speed_m_s)
     << " m/s runs)\n\n| target | speed "
        "[m/s] | implement RMS [mm] | implement max [mm] | detection RMS [mm] | faces with target "
        "[-] | valve at rated flow [-] | scan spacing [mm] | travel during delay + dead time [mm] "
        "|\n| --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
  for (const auto& [target, reference] : beyond.targets) {
    const scenario::Scenario& s = v.scenarioOf(reference);
    // One face of the run's mirror [s].
    const double face_s = 60.0 / s.sensor.mirror_rpm / s.sensor.mirror_faces;
    std::vector<std::pair<std::string, std::string>> rows{
        {numberText(s.tractor.speed_m_s), reference}};
    for (const std::string& speed : beyond.speeds_m_s)
      rows.emplace_back(speed, BeyondRuns::runKey(target, speed));
    for (const auto& [speed_text, key] : rows) {
      const double speed = std::stod(speed_text);
      md << "| " << target << " | " << speed_text << " | "
         << v.meanSpread(key, metric::kImplementRms.name) << " | "
         << numberText(v.mean(key, metric::kImplementMax.name)) << " | "
         << numberText(v.mean(key, metric::kDetectionRms.name)) << " | "
         << numberText(v.mean(key, metric::kDetectionFoundFraction.name), 2) << " | "
         << numberText(v.mean(key, metric::kValveSaturatedFraction.name), 2) << " | "
         << numberText(speed * face_s * 1e3) << " | " << numberText(speed * reaction_s * 1e3)
         << " |\n";
    }
  }
  v.extra_markdown.push_back(md.str());
}

// The closed loop's gain at f_hz [dB], linear in log frequency between the
// measured points around it; NaN outside them.
double gainAt(const std::vector<metrics::BodePoint>& points, double f_hz) {
  for (std::size_t i = 1; i < points.size(); ++i) {
    const metrics::BodePoint& a = points[i - 1];
    const metrics::BodePoint& b = points[i];
    if (a.frequency_hz <= f_hz && f_hz <= b.frequency_hz) {
      const double t = std::log(f_hz / a.frequency_hz) / std::log(b.frequency_hz / a.frequency_hz);
      return a.gain_db + t * (b.gain_db - a.gain_db);
    }
  }
  return std::nan("");
}

// Chapter 2's requirements: the actuator speed the weave demands at
// 2.0 m/s against 6.6 cm/s (seeding, transplanting) and 10 cm/s
// (cultivation) and against what the modelled valve delivers; the closed
// loop's gain over the 0.12-0.18 Hz the thesis asks it to track.
void requirementRows(Validation& v, const Measured& m, const ThesisReferences& refs,
                     const scenario::HydraulicsParams& valve_ran, bool with_beyond) {
  const Requirements& req = refs.requirements;
  std::ostringstream md;
  md << "### Requirements (chapter 2)\n\n| requirement | thesis | rowsim |\n| --- | --- | --- |\n";
  for (const auto& target : refs.beyond.targets) {
    md << "| actuator speed the weave demands at " << req.speed_m_s << " m/s, " << target.first
       << " (95th percentile of the tractor's lateral speed, station to station) [mm/s] | "
       << req.actuator_speed_text << " | "
       << (with_beyond ? v.meanSpread(BeyondRuns::runKey(target.first, req.speed_m_s),
                                      metric::kWeaveSpeedP95.name)
                       : "needs the " + req.speed_m_s + " m/s runs (without --no-beyond)")
       << " |\n";
  }
  const hydraulics::ValveParams valve = run::valveParams(valve_ran);
  md << "| the modelled valve's top cylinder speed (rated flow over the annulus; "
     << numberText(valve.speed_per_volt_m_s * valve.v_max_v * 1e3) << " mm/s at "
     << numberText(valve.v_max_v) << " V before that) [mm/s] | at least the demand | "
     << numberText(valve.max_speed_m_s * 1e3) << " |\n";
  // The band's ends and middle.
  const double lo_hz = req.tracking_band_lo_hz;
  const double hi_hz = req.tracking_band_hi_hz;
  std::ostringstream gains;
  for (const double f_hz : {lo_hz, 0.5 * (lo_hz + hi_hz), hi_hz}) {
    gains << (f_hz == lo_hz ? "" : ", ") << numberText(gainAt(m.reference, f_hz), 2) << " dB at "
          << f_hz << " Hz";
  }
  md << "| closed-loop gain over " << lo_hz << "-" << hi_hz << " Hz (frequency response, dead band "
     << m.reference_deadband_mm
     << " mm, between measured points) | tracks lateral variation there | " << gains.str()
     << " |\n\n";
  v.extra_markdown.push_back(md.str());
}

std::string markdown(const Validation& v, const ValidationRun& r) {
  std::ostringstream md;
  md << "## Validation table\n\nGenerated by `rowsim validate --seeds " << r.seeds
     << (r.engine.onSlurm() ? std::string(" --engine slurm")
                            : " -j " + std::to_string(r.engine.jobs))
     << (r.no_beyond ? " --no-beyond" : "");
  for (const std::string& set : r.sets) md << " --set " << set;
  md << "` (rowsim " << rowsimVersion()
     << "). Each rowsim figure is the mean ± standard deviation over the seeds; a band applies to "
        "the mean.\n\n";
  md << "| experiment | quantity | thesis | rowsim | band | verdict |\n| --- | --- | --- | --- | "
        "--- | --- |\n";
  for (const Row& row : v.rows()) {
    md << "| " << row.experiment << " | " << row.quantity << " | " << row.thesis << " | "
       << row.rowsim << " | " << row.band << " | "
       << (row.verdict == Verdict::kFail ? "**FAIL**" : name(row.verdict)) << " |\n";
  }
  md << "\n";
  for (const auto& extra : v.extra_markdown) md << extra << "\n";
  md << "### Plots\n\n";
  for (const auto& p : v.plots) md << "![" << p << "](plots/" << p << ")\n\n";
  return md.str();
}

}  // namespace

int runValidation(const ValidationRun& request) {
  // A bad --set is refused before anything is written.
  scenario::Scenario check;
  for (const std::string& set : request.sets) {
    scenario::applyOverride(check, set, "--set " + set);
  }
  OutputFolder folder(request.out_dir, "validate");
  Validation v(request, folder.staging());
  const ThesisReferences refs = loadReferences(thesisReferencesFile());
  const Grids grids = loadGrids(refs);
  addExperiments(v, request, refs, grids);
  if (!request.quiet) {
    std::cerr << "validate: " << v.cases().size() << " runs"
              << (request.engine.onSlurm()
                      ? std::string(" on Slurm")
                      : ", " + std::to_string(request.engine.jobs) + " at a time")
              << "\n";
  }
  v.run();
  for (std::size_t i = 0; i < v.results().size(); ++i) {
    if (v.results()[i].exit_code != 0 && v.results()[i].exit_code != 1) {
      std::cerr << "run " << v.cases()[i].label << " failed:\n" << v.results()[i].log;
    }
  }
  copyPlots(v, refs, "step_response.png");
  Measured m;
  m.best_grid_pair = gridTable(v, grids);
  const auto points = frequencyTable(v, grids);
  m.reference_deadband_mm = grids.crank_deadbands_mm.front();
  const auto reference = points.find(m.reference_deadband_mm);
  if (reference != points.end()) m.reference = reference->second;
  const auto wider = points.find(grids.crank_deadbands_mm.back());
  if (wider != points.end()) m.wider = wider->second;
  m.frequencies_hz = grids.frequencies_hz;
  bodePlot(v, grids, points, refs);
  copyPlots(v, refs, "field_run.png");
  for (const ReferenceRow& ref : refs.rows) evaluate(v, ref, m);
  if (!request.no_beyond) {
    // The mirror: 140 rpm, six faces.
    const double reaction_s = *referenceRow(refs.rows, "step_60mm.controller_delay").thesis +
                              *referenceRow(refs.rows, "step_60mm.dead_time").thesis;
    beyondRows(v, refs.beyond, reaction_s);
  }
  requirementRows(v, m, refs, v.scenarioOf(refs.runs.front().key).hydraulics, !request.no_beyond);

  const std::string md = markdown(v, request);
  std::ofstream(folder.staging() / "validation.md") << md;
  nlohmann::json json;
  for (const Row& row : v.rows()) {
    json["rows"].push_back({{"id", row.id},
                            {"experiment", row.experiment},
                            {"quantity", row.quantity},
                            {"thesis", row.thesis},
                            {"rowsim", row.rowsim},
                            {"band", row.band},
                            {"verdict", name(row.verdict)}});
  }
  json["seeds"] = request.seeds;
  json["sets"] = request.sets;
  json["rowsim_version"] = rowsimVersion();
  json["passed"] = !v.anyFailed();
  run::writeJson(json, folder.staging() / "validation.json");
  const bool failed = v.anyFailed();
  folder.commit();
  if (!request.quiet) {
    std::cout << std::left << std::setw(42) << "experiment" << std::setw(46) << "quantity"
              << std::setw(14) << "thesis" << std::setw(36) << "rowsim" << std::setw(18) << "band"
              << "verdict\n";
    for (const Row& row : v.rows()) {
      std::cout << std::left << std::setw(42) << row.experiment.substr(0, 41) << std::setw(46)
                << row.quantity.substr(0, 45) << std::setw(14) << row.thesis.substr(0, 13)
                << std::setw(36) << row.rowsim.substr(0, 35) << std::setw(18)
                << row.band.substr(0, 17) << name(row.verdict) << "\n";
    }
    std::cout << "wrote " << folder.target().string() << "/validation.md\n";
  }
  return failed ? 1 : 0;
}

}  // namespace rowsim::app
