#include "sim/app/validate_command.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>

#include <CLI/CLI.hpp>

#include "render/plot/figure_writer.hpp"
#include "render/plot/thesis_figures.hpp"
#include "sim/app/case_runner.hpp"
#include "sim/app/output_folder.hpp"
#include "sim/app/run_pipeline.hpp"
#include "sim/metrics/bode.hpp"
#include "sim/metrics/series.hpp"
#include "sim/run/outputs.hpp"
#include "sim/scenario/scenario.hpp"

#ifndef ROWSIM_DATA_DIR
#error "ROWSIM_DATA_DIR must name the repository root"
#endif

namespace rowsim::app {
namespace {

const std::filesystem::path kData = ROWSIM_DATA_DIR;
const std::vector<double> kFrequencies_hz = {0.025, 0.033, 0.040, 0.050, 0.060, 0.080,
                                             0.100, 0.170, 0.200, 0.250, 0.330};
const double kSpeeds_m_s[3] = {0.5, 1.0, 1.5};
const char* kSpeedNames[3] = {"0.5", "1.0", "1.5"};

std::string fmt(double v, int precision = 3) {
  std::ostringstream out;
  out << std::setprecision(precision) << v;
  return out.str();
}

// One line of the table: a measured quantity against the thesis.
struct Row {
  std::string experiment;
  std::string quantity;
  std::string thesis;
  std::string rowsim;
  std::string band;
  std::string verdict;  // "pass", "FAIL" or "report" (no band)
};

class Validation {
 public:
  Validation(const ValidateRequest& request, const std::filesystem::path& dir)
      : request_(request), dir_(dir) {}

  // K seeds of one scenario with overrides, under runs/<key>/<seed>.
  void add(const std::string& key, const std::filesystem::path& scenario, std::vector<std::string> sets,
           int seeds) {
    for (int seed = 1; seed <= seeds; ++seed) {
      Case c{key + "#" + std::to_string(seed), scenario, sets, dir_ / "runs" / key / std::to_string(seed)};
      c.sets.push_back("sim.seed=" + std::to_string(seed));
      c.report = seed == 1;
      by_key_[key].push_back(cases_.size());
      cases_.push_back(c);
    }
  }

  void run() { results_ = runCases(cases_, request_.jobs, request_.quiet); }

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
  std::string meanSpread(const std::string& key, const std::string& metric, double scale = 1.0) const {
    const auto v = values(key, metric);
    if (v.empty()) return "not measured";
    const metrics::Spread s = metrics::spread(v);
    return fmt(s.mean * scale) + " ± " + fmt(s.stddev * scale, 2) + " (n=" + std::to_string(s.count) + ")";
  }
  std::filesystem::path firstRun(const std::string& key) const { return dir_ / "runs" / key / "1"; }

  // A band on the mean over seeds.
  void band(const std::string& experiment, const std::string& quantity, const std::string& key,
            const std::string& metric, const std::string& thesis, double lo, double hi) {
    const double m = mean(key, metric);
    rows_.push_back({experiment, quantity, thesis, meanSpread(key, metric),
                     "[" + fmt(lo) + ", " + fmt(hi) + "]", std::isfinite(m) && m >= lo && m <= hi ? "pass" : "FAIL"});
  }
  void check(const std::string& experiment, const std::string& quantity, const std::string& thesis,
             const std::string& rowsim, const std::string& band, bool pass) {
    rows_.push_back({experiment, quantity, thesis, rowsim, band, pass ? "pass" : "FAIL"});
  }
  void report(const std::string& experiment, const std::string& quantity, const std::string& thesis,
              const std::string& rowsim) {
    rows_.push_back({experiment, quantity, thesis, rowsim, "—", "report"});
  }

  const std::vector<Row>& rows() const { return rows_; }
  std::vector<std::string> extra_markdown;  // further tables (Bode, figure 6.5 grid, beyond)
  std::vector<std::string> plots;           // under plots/

  bool anyFailed() const {
    bool failed = std::any_of(rows_.begin(), rows_.end(), [](const Row& r) { return r.verdict == "FAIL"; });
    for (const CaseResult& r : results_) failed = failed || r.exit_code > 1;
    return failed;
  }
  const std::vector<CaseResult>& results() const { return results_; }
  const std::vector<Case>& cases() const { return cases_; }
  void copyPlot(const std::filesystem::path& from, const std::string& name) {
    std::error_code ec;
    std::filesystem::create_directories(dir_ / "plots");
    std::filesystem::copy_file(from, dir_ / "plots" / name, std::filesystem::copy_options::overwrite_existing, ec);
    if (!ec) plots.push_back(name);
  }
  const std::filesystem::path& dir() const { return dir_; }

 private:
  ValidateRequest request_;
  std::filesystem::path dir_;
  std::vector<Case> cases_;
  std::map<std::string, std::vector<std::size_t>> by_key_;
  std::vector<CaseResult> results_;
  std::vector<Row> rows_;
};

std::string key2(const char* a, const std::string& b) { return std::string(a) + "_" + b; }

void addExperiments(Validation& v, const ValidateRequest& r) {
  const auto indoor = kData / "scenarios" / "indoor";
  const auto field = kData / "scenarios" / "field";
  const int K = r.seeds;
  const int few = std::min(K, 3);
  for (const char* st : {"60", "100", "140"}) {
    v.add(key2("step", st), indoor / (std::string("step_") + st + "mm.yaml"), {}, K);
  }
  for (int n : {1, 3, 5}) {
    for (int d : {10, 15, 20, 25}) {
      for (const char* st : {"60", "100", "140"}) {
        v.add("grid_N" + std::to_string(n) + "_D" + std::to_string(d) + "_" + st, indoor / "step_base.yaml",
              {"controller.moving_average=" + std::to_string(n), "controller.deadband_mm=" + std::to_string(d),
               std::string("rig.step_mm=") + st},
              few);
      }
    }
  }
  for (int d : {10, 20}) {
    for (double f : kFrequencies_hz) {
      v.add("crank_D" + std::to_string(d) + "_" + fmt(f), indoor / "crank_base.yaml",
            {"controller.deadband_mm=" + std::to_string(d), "rig.frequency_hz=" + fmt(f)}, K);
    }
  }
  for (int h : {300, 400, 500}) {
    v.add("static_h" + std::to_string(h), indoor / "static_detection.yaml",
          {"sensor.mount_height_mm=" + std::to_string(h)}, K);
  }
  for (const char* sp : kSpeedNames) {
    v.add(key2("groove", sp), field / (std::string("line_marker_") + sp + ".yaml"), {}, K);
    v.add(key2("soybean", sp), field / (std::string("soybean_") + sp + ".yaml"), {}, K);
  }
  if (!r.no_beyond) {
    for (const char* sp : {"2.0", "2.5", "3.0"}) {
      v.add(key2("beyond_groove", sp), field / "line_marker_1.5.yaml", {std::string("tractor.speed_m_s=") + sp}, few);
      v.add(key2("beyond_soybean", sp), field / "soybean_1.5.yaml", {std::string("tractor.speed_m_s=") + sp}, few);
    }
  }
}

void stepRows(Validation& v) {
  const std::pair<const char*, std::pair<double, double>> steps[] = {
      {"60", {1.0, 60}}, {"100", {1.4, 74}}, {"140", {1.4, 100}}};
  for (const auto& [st, thesis] : steps) {
    const std::string key = key2("step", st);
    const std::string exp = std::string("step ") + st + " mm (table 6.2, N=3, D=10)";
    v.band(exp, "controller delay [s]", key, "controller_delay_s", "0.22", 0.17, 0.27);
    v.band(exp, "valve dead time [s]", key, "dead_time_s", "0.07", 0.05, 0.09);
    v.band(exp, "settling time [s]", key, "settling_time_s", fmt(thesis.first), thesis.first - 0.3, thesis.first + 0.3);
    v.band(exp, "cylinder speed [mm/s]", key, "cylinder_speed_mm_s", fmt(thesis.second), 0.75 * thesis.second,
           1.25 * thesis.second);
    v.copyPlot(v.firstRun(key) / "step_response.png", std::string("step_") + st + "mm.png");
  }
  const double s60 = v.mean("step_60", "cylinder_speed_mm_s");
  const double s100 = v.mean("step_100", "cylinder_speed_mm_s");
  const double s140 = v.mean("step_140", "cylinder_speed_mm_s");
  v.check("steps (table 6.2)", "larger steps move faster", "60 < 74 < 100 mm/s",
          fmt(s60) + " < " + fmt(s100) + " < " + fmt(s140), "increasing", s60 < s100 && s100 < s140);
}

void gridRows(Validation& v) {
  // One figure of merit for time and error together: the response time plus
  // the time the cylinder's slowest speed (at the valve's 1 V) needs to
  // cover the residual error.
  const scenario::HydraulicsParams valve;
  const double slowest_mm_s = valve.speed_per_volt_mm_s * valve.v_min_v;
  std::ostringstream md;
  md << "### Figure 6.5 grid: response time (controller delay + dead time + settling) [s] / residual error [mm] / "
        "score = time + error / " << fmt(slowest_mm_s) << " mm/s [s], mean over the three steps\n\n"
        "| N \\ D | 10 mm | 15 mm | 20 mm | 25 mm |\n| --- | --- | --- | --- | --- |\n";
  double best = 1e9;
  std::string best_pair;
  for (int n : {1, 3, 5}) {
    md << "| " << n << " |";
    for (int d : {10, 15, 20, 25}) {
      double time = 0, error = 0;
      int count = 0;
      for (const char* st : {"60", "100", "140"}) {
        const std::string key = "grid_N" + std::to_string(n) + "_D" + std::to_string(d) + "_" + st;
        const double t = v.mean(key, "controller_delay_s") + v.mean(key, "dead_time_s") + v.mean(key, "settling_time_s");
        if (std::isfinite(t)) {
          time += t;
          error += v.mean(key, "residual_error_mm");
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
      md << " " << fmt(time) << " / " << fmt(error, 2) << " / " << fmt(score) << " |";
      if (count == 3 && score < best) {
        best = score;
        best_pair = "N=" + std::to_string(n) + ", D=" + std::to_string(d);
      }
    }
    md << "\n";
  }
  v.extra_markdown.push_back(md.str());
  v.check("figure 6.5 grid", "best step response (shortest response time + error)", "N=3, D=10", best_pair,
          "N=3, D=10", best_pair == "N=3, D=10");
}

void frequencyRows(Validation& v) {
  std::vector<plot::BodeSeries> series;
  std::map<int, std::vector<metrics::BodePoint>> points;
  std::ostringstream md;
  md << "### Frequency response (table 6.1), mean over seeds\n\n| f [Hz] | gain D=10 [dB] | lag D=10 [deg] | "
        "stairs/cycle D=10 | gain D=20 [dB] | lag D=20 [deg] | stairs/cycle D=20 |\n| --- | --- | --- | --- | --- | --- | --- |\n";
  for (double f : kFrequencies_hz) {
    md << "| " << fmt(f) << " |";
    for (int d : {10, 20}) {
      const std::string key = "crank_D" + std::to_string(d) + "_" + fmt(f);
      const double g = v.mean(key, "gain_db");
      const double p = v.mean(key, "phase_lag_deg");
      md << " " << fmt(g) << " | " << fmt(p) << " | " << fmt(v.mean(key, "stairs_per_cycle")) << " |";
      if (std::isfinite(g) && std::isfinite(p)) points[d].push_back({f, g, p});
    }
    md << "\n";
  }
  v.extra_markdown.push_back(md.str());
  const auto& p10 = points[10];
  if (p10.size() < 3) {
    v.check("frequency response", "Bode data", "11 frequencies", "missing", "—", false);
    return;
  }
  const metrics::Bandwidth bw = metrics::bandwidth3dB(p10);
  double bandwidth = bw.bandwidth_3db_hz;
  std::string shown = fmt(bandwidth);
  if (bw.beyond_measured_range) {
    // Not reached within the thesis's frequencies: extend the last two
    // points' slope in log f to -3 dB.
    const auto& a = p10[p10.size() - 2];
    const auto& b = p10.back();
    const double slope = (b.gain_db - a.gain_db) / (std::log10(b.frequency_hz) - std::log10(a.frequency_hz));
    bandwidth = slope < 0 ? b.frequency_hz * std::pow(10.0, (-3.0 - b.gain_db) / slope) : INFINITY;
    shown = "> 0.33 (not reached; extrapolated " + fmt(bandwidth) + ")";
  }
  v.check("frequency response D=10 (fig. 6.30)", "-3 dB bandwidth [Hz]", "0.25", shown, "[0.18, 0.35]",
          bw.found && bandwidth >= 0.18 && bandwidth <= 0.35);
  v.band("frequency response D=10 (fig. 6.30)", "phase lag at 0.25 Hz [deg]", "crank_D10_0.25", "phase_lag_deg", "56",
         44, 68);
  v.report("frequency response D=10 (fig. 6.30)", "gain at 0.25 Hz [dB]", "-3 (edge of the band)",
           v.meanSpread("crank_D10_0.25", "gain_db"));
  bool falls = true, grows = true;
  for (std::size_t i = 1; i < p10.size(); ++i) {
    falls = falls && p10[i].gain_db < p10[i - 1].gain_db + 0.2;  // the dead band's ripple at low f
    grows = grows && p10[i].phase_lag_deg > p10[i - 1].phase_lag_deg;
  }
  v.check("frequency response D=10", "gain falls with frequency", "falls", falls ? "falls" : "does not fall",
          "non-increasing (0.2 dB ripple)", falls);
  v.check("frequency response D=10", "phase lag grows with frequency", "grows", grows ? "grows" : "does not grow",
          "increasing", grows);
  auto lagAt = [&](double f) {
    for (const auto& p : p10) {
      if (std::abs(p.frequency_hz - f) < 1e-9) return p.phase_lag_deg;
    }
    return std::nan("");
  };
  const double below = (lagAt(0.1) - lagAt(0.025)) / std::log10(0.1 / 0.025);
  const double above = (lagAt(0.33) - lagAt(0.1)) / std::log10(0.33 / 0.1);
  v.check("frequency response D=10", "lag steeper above 0.1 Hz [deg/decade]", "sharply above 0.1 Hz",
          fmt(below) + " below, " + fmt(above) + " above", "above >= 2 x below", above >= 2.0 * below);
  double lag10 = 0, lag20 = 0;
  for (const auto& p : points[10]) lag10 += p.phase_lag_deg / points[10].size();
  for (const auto& p : points[20]) lag20 += p.phase_lag_deg / std::max<std::size_t>(points[20].size(), 1);
  v.check("frequency response", "D=20 lags more than D=10 (mean lag) [deg]", "larger with D=20",
          fmt(lag20) + " vs " + fmt(lag10), "D=20 > D=10", lag20 > lag10);
  bool stairs_low = true, none_high = true;
  std::string low_text, high_text;
  for (double f : kFrequencies_hz) {
    const double s = v.mean("crank_D10_" + fmt(f), "stairs_per_cycle");
    if (f < 0.1 - 1e-9) {
      stairs_low = stairs_low && s > 2.0;
      low_text += fmt(s, 2) + " ";
    } else if (f >= 0.17 - 1e-9) {
      none_high = none_high && s <= 2.0;
      high_text += fmt(s, 2) + " ";
    }
  }
  v.check("staircase D=10", "stops per cycle below 0.1 Hz", "staircase", low_text,
          "> 2 (more than the two reversals)", stairs_low);
  v.check("staircase D=10", "stops per cycle from 0.17 Hz", "none (valve stays open)", high_text,
          "<= 2 (reversals only)", none_high);
  series.push_back({"rowsim, D = 10 mm", points[10], bw});
  series.push_back({"rowsim, D = 20 mm", points[20], metrics::bandwidth3dB(points[20])});
  const plot::BodeSeries thesis{"thesis (fig. 6.30): -3 dB at 0.25 Hz, 56 deg", {{0.25, -3.0, 56.0}}, std::nullopt};
  std::filesystem::create_directories(v.dir() / "plots");
  plot::writeFigure(plot::bodeFigure("Frequency response: rowsim against the thesis", series, {thesis}),
                    v.dir() / "plots" / "bode");
  v.plots.push_back("bode.png");
}

void detectionRows(Validation& v) {
  for (int h : {300, 400, 500}) {
    v.band("detection, static indoor (ch. 4)", "detection RMS, sensor at " + std::to_string(h) + " mm [mm]",
           "static_h" + std::to_string(h), "detection_rms_mm", "<= 5.7", 0, 5.7);
  }
  for (int i = 0; i < 3; ++i) {
    v.band("detection, groove in the field (ch. 4)", std::string("detection RMS at ") + kSpeedNames[i] + " m/s [mm]",
           key2("groove", kSpeedNames[i]), "detection_rms_mm", "< 20", 0, 20);
  }
  const double g05 = v.mean("groove_0.5", "detection_rms_mm");
  const double g15 = v.mean("groove_1.5", "detection_rms_mm");
  v.check("detection, groove in the field (ch. 4)", "not growing with speed (1.5 / 0.5 m/s)", "independent of speed",
          fmt(g15 / g05), "[0.67, 1.5]", g15 / g05 >= 0.67 && g15 / g05 <= 1.5);
  v.band("detection, soybean (ch. 4)", "detection RMS at 0.5 m/s [mm]", "soybean_0.5", "detection_rms_mm", "17",
         17 * 0.7, 17 * 1.3);
  v.report("detection, soybean (ch. 4)", "detection RMS at 1.0 m/s [mm]", "between 17 and 29",
           v.meanSpread("soybean_1.0", "detection_rms_mm"));
  v.band("detection, soybean (ch. 4)", "detection RMS at 1.5 m/s [mm]", "soybean_1.5", "detection_rms_mm", "29",
         29 * 0.7, 29 * 1.3);
  const double s05 = v.mean("soybean_0.5", "detection_rms_mm");
  const double s15 = v.mean("soybean_1.5", "detection_rms_mm");
  v.check("detection, soybean (ch. 4)", "grows with speed", "17 -> 29 mm", fmt(s05) + " -> " + fmt(s15),
          "1.5 m/s > 0.5 m/s", s15 > s05);
}

void fieldRows(Validation& v) {
  const double tractor_groove[3] = {43.3, 50.8, 66.7};
  const double implement_groove[3] = {13.1, 14.5, 19.4};
  const double tractor_soy[3] = {59.7, 43.7, 47.8};
  for (int i = 0; i < 3; ++i) {
    const std::string g = key2("groove", kSpeedNames[i]);
    const std::string exp = std::string("groove ") + kSpeedNames[i] + " m/s (table 6.3)";
    v.band(exp, "tractor centre RMS [mm]", g, "tractor_rms_mm", fmt(tractor_groove[i]), 0.85 * tractor_groove[i],
           1.15 * tractor_groove[i]);
    v.band(exp, "implement centre RMS [mm]", g, "implement_rms_mm", fmt(implement_groove[i]),
           0.75 * implement_groove[i], 1.25 * implement_groove[i]);
    v.band(exp, "implement largest error [mm]", g, "implement_max_mm", "<= about 37", 0, 40);
    v.band(exp, "implement / tractor RMS", g, "implement_to_tractor_rms_ratio", "about 0.3", 0.2, 0.4);
    v.copyPlot(v.firstRun(g) / "field_run.png", std::string("line_marker_") + kSpeedNames[i] + ".png");
  }
  for (int i = 0; i < 3; ++i) {
    const std::string s = key2("soybean", kSpeedNames[i]);
    const std::string exp = std::string("soybean ") + kSpeedNames[i] + " m/s (table 6.4)";
    v.band(exp, "tractor centre RMS [mm]", s, "tractor_rms_mm", fmt(tractor_soy[i]), 0.85 * tractor_soy[i],
           1.15 * tractor_soy[i]);
    v.report(exp, "implement centre RMS [mm] (prediction)", "withheld", v.meanSpread(s, "implement_rms_mm"));
    v.report(exp, "implement largest error [mm] (prediction)", "withheld", v.meanSpread(s, "implement_max_mm"));
    v.copyPlot(v.firstRun(s) / "field_run.png", std::string("soybean_") + kSpeedNames[i] + ".png");
  }
}

void beyondRows(Validation& v, double face_s) {
  std::ostringstream md;
  md << "### Beyond the thesis: faster travel (weave of the 1.5 m/s runs)\n\n| target | speed [m/s] | implement RMS [mm] | "
        "implement max [mm] | detection RMS [mm] | faces with target [-] | valve at rated flow [-] | scan spacing "
        "[mm] | travel during delay + dead time [mm] |\n| --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
  for (const char* target : {"groove", "soybean"}) {
    for (const char* sp : {"1.5", "2.0", "2.5", "3.0"}) {
      const std::string key = std::string(sp) == "1.5" ? key2(target, sp) : std::string("beyond_") + target + "_" + sp;
      const double speed = std::stod(sp);
      md << "| " << target << " | " << sp << " | " << v.meanSpread(key, "implement_rms_mm") << " | "
         << fmt(v.mean(key, "implement_max_mm")) << " | " << fmt(v.mean(key, "detection_rms_mm")) << " | "
         << fmt(v.mean(key, "detection_found_fraction"), 2) << " | " << fmt(v.mean(key, "valve_saturated_fraction"), 2)
         << " | " << fmt(speed * face_s * 1e3) << " | " << fmt(speed * 0.29 * 1e3) << " |\n";
    }
  }
  v.extra_markdown.push_back(md.str());
}

std::string markdown(const Validation& v, const ValidateRequest& r) {
  std::ostringstream md;
  md << "## Validation table\n\nGenerated by `rowsim validate --seeds " << r.seeds << " -j " << r.jobs
     << (r.no_beyond ? " --no-beyond" : "") << "` (rowsim " << rowsimVersion()
     << "). Each rowsim figure is the mean ± standard deviation over the seeds; a band applies to the mean.\n\n";
  md << "| experiment | quantity | thesis | rowsim | band | verdict |\n| --- | --- | --- | --- | --- | --- |\n";
  for (const Row& row : v.rows()) {
    md << "| " << row.experiment << " | " << row.quantity << " | " << row.thesis << " | " << row.rowsim << " | "
       << row.band << " | " << (row.verdict == "FAIL" ? "**FAIL**" : row.verdict) << " |\n";
  }
  md << "\n";
  for (const auto& extra : v.extra_markdown) md << extra << "\n";
  md << "### Plots\n\n";
  for (const auto& p : v.plots) md << "![" << p << "](plots/" << p << ")\n\n";
  return md.str();
}

}  // namespace

void addValidateCommand(CLI::App& app, ValidateRequest& request) {
  CLI::App* validate = app.add_subcommand("validate", "Reproduce the thesis's experiments and check the bands");
  validate->add_option("--out", request.out_dir, "output folder (default out/validate)");
  validate->add_option("-j,--jobs", request.jobs, "runs at once")->check(CLI::Range(1, 256));
  validate->add_option("--seeds", request.seeds, "seeds per experiment (the thesis bands apply to the mean)")
      ->check(CLI::Range(1, 100));
  validate->add_flag("--no-beyond", request.no_beyond, "skip the runs beyond the thesis (2.0-3.0 m/s)");
  validate->add_flag("--quiet", request.quiet, "no progress on the terminal");
}

int validateCommand(const ValidateRequest& request) {
  OutputFolder folder(request.out_dir, "validate");
  Validation v(request, folder.staging());
  addExperiments(v, request);
  if (!request.quiet) std::cerr << "validate: " << v.cases().size() << " runs, " << request.jobs << " at a time\n";
  v.run();
  for (std::size_t i = 0; i < v.results().size(); ++i) {
    if (v.results()[i].exit_code > 1) {
      std::cerr << "run " << v.cases()[i].label << " failed:\n" << v.results()[i].log;
    }
  }
  stepRows(v);
  gridRows(v);
  frequencyRows(v);
  detectionRows(v);
  fieldRows(v);
  if (!request.no_beyond) beyondRows(v, 60.0 / 140.0 / 6.0);

  const std::string md = markdown(v, request);
  std::ofstream(folder.staging() / "validation.md") << md;
  nlohmann::json json;
  for (const Row& row : v.rows()) {
    json["rows"].push_back({{"experiment", row.experiment}, {"quantity", row.quantity}, {"thesis", row.thesis},
                            {"rowsim", row.rowsim}, {"band", row.band}, {"verdict", row.verdict}});
  }
  json["seeds"] = request.seeds;
  json["rowsim_version"] = rowsimVersion();
  json["passed"] = !v.anyFailed();
  run::writeJson(json, folder.staging() / "validation.json");
  const bool failed = v.anyFailed();
  folder.commit();
  if (!request.quiet) {
    std::cout << std::left << std::setw(42) << "experiment" << std::setw(46) << "quantity" << std::setw(14) << "thesis"
              << std::setw(36) << "rowsim" << std::setw(18) << "band" << "verdict\n";
    for (const Row& row : v.rows()) {
      std::cout << std::left << std::setw(42) << row.experiment.substr(0, 41) << std::setw(46)
                << row.quantity.substr(0, 45) << std::setw(14) << row.thesis.substr(0, 13) << std::setw(36)
                << row.rowsim.substr(0, 35) << std::setw(18) << row.band.substr(0, 17) << row.verdict << "\n";
    }
    std::cout << "wrote " << folder.target().string() << "/validation.md\n";
  }
  return failed ? 1 : 0;
}

}  // namespace rowsim::app
