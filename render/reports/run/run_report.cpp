// A run's report plots (thesis figure styles) and its report.html.

#include "render/reports/run/run_report.hpp"

#include <algorithm>
#include <iomanip>
#include <map>
#include <sstream>

#include "render/reports/html/report.hpp"
#include "render/reports/plot/figure_writer.hpp"
#include "render/reports/plot/thesis_figures.hpp"
#include "sim/metrics/metric_table.hpp"
#include "sim/run/lateral_spectra.hpp"

namespace rowsim::render {
namespace {

std::string formatNumber(const nlohmann::json& v) {
  if (v.is_number_integer()) return std::to_string(v.get<long long>());
  std::ostringstream out;
  out << std::setprecision(4) << v.get<double>();
  return out.str();
}

// The metric's unit from the metric table; a dimensionless one is a blank cell.
std::string unitOf(const std::string& name) {
  const metrics::MetricSpec* spec = metrics::findMetric(name);
  return spec == nullptr || std::string(spec->unit) == "-" ? "" : spec->unit;
}

std::vector<report::MetricRow> metricRows(const nlohmann::json& summary) {
  const nlohmann::json& metrics = summary.at("metrics");
  const nlohmann::json& expect = summary.at("scenario").at("expect");
  const nlohmann::json failures = summary.at("expectations").at("failures");
  std::vector<report::MetricRow> rows;
  for (const auto& [name, value] : metrics.items()) {
    if (!value.is_number()) continue;
    report::MetricRow row{name, formatNumber(value), unitOf(name), "", ""};
    if (expect.contains(name)) {
      const nlohmann::json& b = expect[name];
      std::ostringstream e;
      if (b.contains("min")) e << ">= " << b["min"].get<double>() << " ";
      if (b.contains("max")) e << "<= " << b["max"].get<double>();
      row.expectation = e.str();
      // C++17 lambdas cannot capture a structured binding, only a reference made from one.
      const bool is_failed = std::any_of(
          failures.begin(), failures.end(),
          [&metric = name](const nlohmann::json& f) { return f.at("metric") == metric; });
      row.verdict = is_failed ? "fail" : "pass";
    }
    rows.push_back(row);
  }
  return rows;
}

using Images = std::vector<std::filesystem::path>;

void fieldPlots(const run::Simulation& sim, const std::filesystem::path& dir, Images& images) {
  std::vector<double> distance, tractor, implement;
  for (const run::StationRow& st : *sim.stage().stations()) {
    distance.push_back(st.distance_m);
    tractor.push_back(st.tractor_offset_m);
    implement.push_back(st.implement_offset_m);
  }
  if (distance.size() < 2) return;
  const std::string& name = sim.scenario().name;
  plot::writeFigure(plot::fieldRunFigure(name + ": lateral offsets from the target line", distance,
                                         tractor, implement),
                    dir / "field_run");
  images.push_back(dir / "field_run.png");
  if (const auto spectra = run::lateralSpectra(sim)) {
    plot::writeFigure(
        plot::spatialPsdFigure(name + ": lateral offsets' PSD per metre of travel",
                               spectra->tractor.frequency_cpm, spectra->tractor.density_m2_cpm,
                               spectra->implement.density_m2_cpm),
        dir / "psd");
    images.push_back(dir / "psd.png");
  }
}

// The weave's mean square per band of spatial frequency, and the share of
// it the implement removes (summary.json's lateral_psd).
report::ReportSection spectrumSection(const nlohmann::json& psd) {
  report::ReportSection section;
  section.heading = "Weave spectrum";
  section.facts = {{"method", psd.at("method").get<std::string>()},
                   {"segments", std::to_string(psd.at("segments").get<int>())}};
  for (const auto& band : psd.at("bands")) {
    std::ostringstream name;
    name << band.at("from_cpm").get<double>() << "-" << band.at("to_cpm").get<double>()
         << " cycles/m: ";
    section.metrics.push_back({name.str() + "tractor mean square",
                               formatNumber(band.at("tractor_mean_square_mm2")), "mm^2", "", ""});
    section.metrics.push_back({name.str() + "implement mean square",
                               formatNumber(band.at("implement_mean_square_mm2")), "mm^2", "", ""});
    if (band.at("removed_fraction").is_number()) {
      section.metrics.push_back(
          {name.str() + "share removed", formatNumber(band.at("removed_fraction")), "", "", ""});
    }
  }
  return section;
}

void stepPlots(const run::Simulation& sim, const std::filesystem::path& dir, Images& images) {
  const run::RigSeries& r = *sim.stage().rigSeries();
  if (r.t_s.size() < 2) return;
  plot::writeFigure(plot::stepResponseFigure(sim.scenario().name + ": step response", r.t_s,
                                             r.target_y_m, r.implement_y_m, r.voltage_v),
                    dir / "step_response");
  images.push_back(dir / "step_response.png");
}

// Crank and trajectory runs: the target's and the implement's motion.
void rigMotionPlots(const run::Simulation& sim, const std::filesystem::path& dir, Images& images) {
  const run::RigSeries& r = *sim.stage().rigSeries();
  if (r.t_s.size() < 2) return;
  plot::writeFigure(plot::crankFigure(sim.scenario().name + ": target and implement", r.t_s,
                                      r.target_y_m, r.implement_y_m),
                    dir / "rig_motion");
  images.push_back(dir / "rig_motion.png");
}

// The plots each kind of run shows.
using KindPlots = void (*)(const run::Simulation& sim, const std::filesystem::path& dir,
                           Images& images);
const std::map<metrics::RunKind, KindPlots> kKindPlots = {
    {metrics::kFieldRun, fieldPlots},
    {metrics::kStepRun, stepPlots},
    {metrics::kCrankRun, rigMotionPlots},
    {metrics::kTrajectoryRun, rigMotionPlots},
};

// The run's kind as the report names it.
std::string kindFact(const scenario::Scenario& s) {
  if (s.sim.type == scenario::SimType::kRig) return "indoor rig, " + scenario::name(s.rig.motion);
  return "field, " + scenario::name(s.field.target);
}

}  // namespace

void writeRunReport(const run::Simulation& sim, const nlohmann::json& summary,
                    const std::filesystem::path& dir) {
  const scenario::Scenario& s = sim.scenario();
  report::ReportSection section;
  section.heading = "Run";
  section.facts = {{"scenario file", summary.value("scenario_file", "")},
                   {"seed", std::to_string(s.sim.seed)},
                   {"type", kindFact(s)},
                   {"controller", summary.at("controller").value("library", "")},
                   {"controller config", sim.controllerConfig()},
                   {"rowsim", summary.value("rowsim_version", "")}};
  if (s.sim.type == scenario::SimType::kField) {
    std::ostringstream speed;
    speed << s.tractor.speed_m_s << " m/s over " << s.tractor.run_length_m << " m";
    section.facts.emplace_back("travel", speed.str());
  }
  section.metrics = metricRows(summary);
  kKindPlots.at(s.runKind())(sim, dir, section.images);
  const std::filesystem::path frames = dir / "frames";
  if (std::filesystem::exists(frames)) {
    std::vector<std::filesystem::path> stills;
    for (const auto& entry : std::filesystem::directory_iterator(frames))
      stills.push_back(entry.path());
    std::sort(stills.begin(), stills.end());
    if (!stills.empty()) section.images.push_back(stills[stills.size() / 2]);
    // The run's video plays in the page, its first still as the poster.
    if (std::filesystem::exists(dir / "video.mp4")) {
      section.video = "video.mp4";
      if (!stills.empty()) section.video_poster = stills.front();
    }
  }
  const nlohmann::json notes = summary.at("metrics").value("notes", nlohmann::json::array());
  for (const auto& note : notes) section.preformatted += note.get<std::string>() + "\n";
  for (const auto& failure : summary.at("expectations").at("failed")) {
    section.preformatted += "expectation failed: " + failure.get<std::string>() + "\n";
  }
  report::ReportPage page;
  page.title = "rowsim: " + s.name;
  page.subtitle = s.description;
  page.sections.push_back(section);
  if (summary.contains("lateral_psd"))
    page.sections.push_back(spectrumSection(summary["lateral_psd"]));
  report::writeReport(page, dir / "report.html");
}

}  // namespace rowsim::render
