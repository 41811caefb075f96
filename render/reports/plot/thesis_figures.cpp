#include "render/reports/plot/thesis_figures.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "sim/core/units.hpp"

namespace rowsim::plot {
namespace {

constexpr double kThinLine = 1.2;
constexpr double kThickLine = 2.8;
constexpr const char* kTargetColour = "#555555";
constexpr const char* kTractorColour = "#0072b2";
constexpr const char* kImplementColour = "#d55e00";
constexpr const char* kVoltageColour = "#009e73";
// One colour per Bode series, rowsim's first; references reuse them in
// order with other markers.
constexpr std::array<const char*, 5> kSeriesColours{"#d55e00", "#0072b2", "#009e73", "#cc79a7",
                                                    "#e69f00"};
// Open markers for references, so that a rowsim point (filled circle) under
// a reference point of the same colour stays visible.
constexpr std::array<Curve::Marker, 4> kReferenceMarkers{
    Curve::Marker::OpenSquare, Curve::Marker::OpenTriangle, Curve::Marker::OpenCircle,
    Curve::Marker::Cross};

void requireSeries(const std::string& what, const std::vector<double>& x,
                   const std::vector<const std::vector<double>*>& ys) {
  if (x.empty()) throw std::invalid_argument("rowsim::plot::" + what + ": no samples");
  for (const std::vector<double>* y : ys) {
    if (y->size() != x.size()) {
      throw std::invalid_argument("rowsim::plot::" + what + ": series of unequal size (" +
                                  std::to_string(x.size()) + " and " + std::to_string(y->size()) +
                                  " values)");
    }
  }
}

std::vector<double> toMm(const std::vector<double>& values_m) {
  std::vector<double> mm(values_m.size());
  std::transform(values_m.begin(), values_m.end(), mm.begin(), [](double m) { return mToMm(m); });
  return mm;
}

Curve line(std::string label, std::vector<double> x, std::vector<double> y, double width,
           const char* colour, Curve::Style style = Curve::Style::Lines) {
  Curve curve;
  curve.label = std::move(label);
  curve.x = std::move(x);
  curve.y = std::move(y);
  curve.line_width = width;
  curve.colour = colour;
  curve.style = style;
  return curve;
}

std::pair<double, double> span(const std::vector<double>& x) {
  const auto [lo, hi] = std::minmax_element(x.begin(), x.end());
  // A single sample still needs a non-empty range.
  return *lo < *hi ? std::make_pair(*lo, *hi) : std::make_pair(*lo - 0.5, *hi + 0.5);
}

// The series' legend entry, with its bandwidth when it is marked.
std::string seriesLabel(const BodeSeries& series) {
  if (!series.bandwidth || !series.bandwidth->found) return series.label;
  const metrics::Bandwidth& bw = *series.bandwidth;
  std::array<char, 96> text{};
  if (bw.beyond_measured_range) {
    std::snprintf(text.data(), text.size(), " (-3 dB above %.3g Hz)", bw.bandwidth_3db_hz);
  } else {
    std::snprintf(text.data(), text.size(), " (-3 dB at %.3g Hz, lag %.0f deg)",
                  bw.bandwidth_3db_hz, bw.phase_lag_deg);
  }
  return series.label + text.data();
}

// Appends one series' gain and phase curves (and its bandwidth marker) to
// the two Bode panels.
void addBodeSeries(const BodeSeries& series, bool reference, std::size_t index, Panel& gain,
                   Panel& phase) {
  if (series.points.empty()) {
    throw std::invalid_argument("rowsim::plot::bodeFigure: series '" + series.label +
                                "' has no points");
  }
  std::vector<metrics::BodePoint> points = series.points;
  std::sort(points.begin(), points.end(),
            [](const auto& a, const auto& b) { return a.frequency_hz < b.frequency_hz; });
  Curve gain_curve;
  gain_curve.label = seriesLabel(series);
  gain_curve.colour = kSeriesColours[index % kSeriesColours.size()];
  gain_curve.style = reference ? Curve::Style::Points : Curve::Style::LinesPoints;
  gain_curve.marker =
      reference ? kReferenceMarkers[index % kReferenceMarkers.size()] : Curve::Marker::Circle;
  gain_curve.line_width = 2.0;
  gain_curve.point_size = reference ? 2.0 : 1.1;
  Curve phase_curve = gain_curve;
  for (const metrics::BodePoint& p : points) {
    gain_curve.x.push_back(p.frequency_hz);
    gain_curve.y.push_back(p.gain_db);
    phase_curve.x.push_back(p.frequency_hz);
    phase_curve.y.push_back(p.phase_lag_deg);
  }
  phase_curve.label.clear();  // one legend entry per series, in the gain panel
  gain.curves.push_back(std::move(gain_curve));
  phase.curves.push_back(std::move(phase_curve));

  if (series.bandwidth && series.bandwidth->found) {
    const metrics::Bandwidth& bw = *series.bandwidth;
    Curve marker;
    marker.style = Curve::Style::Points;
    marker.marker = Curve::Marker::Diamond;
    marker.point_size = 2.6;
    marker.colour = kSeriesColours[index % kSeriesColours.size()];
    marker.x = {bw.bandwidth_3db_hz};
    Curve phase_marker = marker;
    // On the gain panel the marker sits on the -3 dB line, where the
    // bandwidth is defined (or on the last point when it lies beyond).
    marker.y = {bw.beyond_measured_range ? points.back().gain_db : -3.0};
    phase_marker.y = {bw.phase_lag_deg};
    gain.curves.push_back(std::move(marker));
    phase.curves.push_back(std::move(phase_marker));
  }
}

}  // namespace

Figure fieldRunFigure(const std::string& title, const std::vector<double>& distance_m,
                      const std::vector<double>& tractor_offset_m,
                      const std::vector<double>& implement_offset_m) {
  requireSeries("fieldRunFigure", distance_m, {&tractor_offset_m, &implement_offset_m});
  Panel panel;
  panel.x_label = "travel distance [m]";
  panel.y_label = "lateral offset from the target line [mm] (+ = left)";
  panel.x_range = span(distance_m);
  panel.curves.push_back(
      line("tractor centre", distance_m, toMm(tractor_offset_m), kThinLine, kTractorColour));
  panel.curves.push_back(line("implement (sensor) centre", distance_m, toMm(implement_offset_m),
                              kThickLine, kImplementColour));
  panel.horizontal_lines.push_back({0.0, "target line"});
  Figure figure;
  figure.title = title;
  figure.panels.push_back(std::move(panel));
  return figure;
}

Figure spatialPsdFigure(const std::string& title, const std::vector<double>& frequency_cpm,
                        const std::vector<double>& tractor_m2_cpm,
                        const std::vector<double>& implement_m2_cpm) {
  requireSeries("spatialPsdFigure", frequency_cpm, {&tractor_m2_cpm, &implement_m2_cpm});
  std::vector<double> f, tractor_db, implement_db;
  const auto db = [](double m2_cpm) { return 10.0 * std::log10(std::max(m2_cpm * 1e6, 1e-12)); };
  for (std::size_t k = 1; k < frequency_cpm.size(); ++k) {
    f.push_back(frequency_cpm[k]);
    tractor_db.push_back(db(tractor_m2_cpm[k]));
    implement_db.push_back(db(implement_m2_cpm[k]));
  }
  Panel panel;
  panel.x_label = "spatial frequency [cycles/m]";
  panel.y_label = "PSD [dB re 1 mm^2/(cycle/m)]";
  panel.log_x = true;
  if (!f.empty()) panel.x_range = span(f);
  panel.curves.push_back(line("tractor centre", f, tractor_db, kThinLine, kTractorColour));
  panel.curves.push_back(
      line("implement (sensor) centre", f, implement_db, kThickLine, kImplementColour));
  Figure figure;
  figure.title = title;
  figure.panels.push_back(std::move(panel));
  return figure;
}

Figure stepResponseFigure(const std::string& title, const std::vector<double>& t_s,
                          const std::vector<double>& target_y_m,
                          const std::vector<double>& implement_y_m,
                          const std::vector<double>& voltage_v) {
  requireSeries("stepResponseFigure", t_s, {&target_y_m, &implement_y_m, &voltage_v});
  Panel position;
  position.title = "lateral position";
  position.x_label = "time [s]";
  position.y_label = "lateral position [mm] (+ = left)";
  position.x_range = span(t_s);
  position.curves.push_back(
      line("target", t_s, toMm(target_y_m), kThinLine, kTargetColour, Curve::Style::Steps));
  position.curves.back().dashed = true;
  position.curves.push_back(
      line("implement (sensor centre)", t_s, toMm(implement_y_m), kThickLine, kImplementColour));

  Panel voltage;
  voltage.title = "control voltage";
  voltage.x_label = "time [s]";
  voltage.y_label = "control voltage [V]";
  voltage.x_range = position.x_range;
  voltage.curves.push_back(
      line("valve voltage", t_s, voltage_v, 2.0, kVoltageColour, Curve::Style::Steps));
  voltage.horizontal_lines.push_back({0.0, ""});

  Figure figure;
  figure.title = title;
  figure.panels.push_back(std::move(position));
  figure.panels.push_back(std::move(voltage));
  return figure;
}

Figure crankFigure(const std::string& title, const std::vector<double>& t_s,
                   const std::vector<double>& target_y_m,
                   const std::vector<double>& implement_y_m) {
  requireSeries("crankFigure", t_s, {&target_y_m, &implement_y_m});
  Panel panel;
  panel.x_label = "time [s]";
  panel.y_label = "lateral position [mm] (+ = left)";
  panel.x_range = span(t_s);
  panel.curves.push_back(line("target (crank)", t_s, toMm(target_y_m), kThinLine, kTargetColour));
  panel.curves.back().dashed = true;
  panel.curves.push_back(
      line("implement (sensor centre)", t_s, toMm(implement_y_m), kThickLine, kImplementColour));
  panel.horizontal_lines.push_back({0.0, ""});
  Figure figure;
  figure.title = title;
  figure.panels.push_back(std::move(panel));
  return figure;
}

Figure bodeFigure(const std::string& title, const std::vector<BodeSeries>& rowsim_series,
                  const std::vector<BodeSeries>& reference_series) {
  if (rowsim_series.empty() && reference_series.empty()) {
    throw std::invalid_argument("rowsim::plot::bodeFigure: no series");
  }
  Panel gain;
  gain.title = "gain";
  gain.x_label = "frequency [Hz]";
  gain.y_label = "gain [dB]";
  gain.log_x = true;
  gain.horizontal_lines.push_back({-3.0, "-3 dB"});
  Panel phase;
  phase.title = "phase lag";
  phase.x_label = "frequency [Hz]";
  phase.y_label = "phase lag [deg]";
  phase.log_x = true;

  for (std::size_t i = 0; i < rowsim_series.size(); ++i) {
    addBodeSeries(rowsim_series[i], false, i, gain, phase);
  }
  for (std::size_t i = 0; i < reference_series.size(); ++i) {
    addBodeSeries(reference_series[i], true, i, gain, phase);
  }
  const auto marked = [](const BodeSeries& s) { return s.bandwidth && s.bandwidth->found; };
  if (std::any_of(rowsim_series.begin(), rowsim_series.end(), marked) ||
      std::any_of(reference_series.begin(), reference_series.end(), marked)) {
    gain.horizontal_lines.back().label = "-3 dB (large diamonds: the bandwidths)";
  }

  double f_min = std::numeric_limits<double>::infinity();
  double f_max = 0.0;
  for (const Curve& curve : gain.curves) {
    for (const double f : curve.x) {
      f_min = std::min(f_min, f);
      f_max = std::max(f_max, f);
    }
  }
  if (!(f_min > 0.0) || !std::isfinite(f_max)) {
    throw std::invalid_argument(
        "rowsim::plot::bodeFigure: frequencies must be positive and finite");
  }
  // A margin of 15 % either side on the log axis keeps the end markers off
  // the frame; the ticks are those of table 6.1's range.
  constexpr double kLogMargin = 1.15;
  gain.x_range = std::make_pair(f_min / kLogMargin, f_max * kLogMargin);
  phase.x_range = gain.x_range;
  for (const double tic : {0.01, 0.02, 0.03, 0.05, 0.1, 0.2, 0.3, 0.5, 1.0, 2.0, 3.0, 5.0}) {
    if (tic >= gain.x_range->first && tic <= gain.x_range->second) {
      gain.x_tics.push_back(tic);
      phase.x_tics.push_back(tic);
    }
  }

  Figure figure;
  figure.title = title;
  figure.panels.push_back(std::move(gain));
  figure.panels.push_back(std::move(phase));
  return figure;
}

}  // namespace rowsim::plot
