// Figures in the style of the thesis's chapter 6, built from SI series
// (m, s, V) and plotted in mm, s and V. Each returns a Figure to hand to
// writeFigure; all throw std::invalid_argument on series of unequal size
// or without values.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "render/reports/plot/figure.hpp"
#include "sim/metrics/bode.hpp"

namespace rowsim::plot {

// Figures 6.31/6.32: lateral offset from the target line [mm] (+ = left of
// travel) against travel distance [m]; tractor centre thin, implement
// (sensor) centre thick, the target line at zero.
Figure fieldRunFigure(const std::string& title, const std::vector<double>& distance_m,
                      const std::vector<double>& tractor_offset_m,
                      const std::vector<double>& implement_offset_m);

// Chapter 2's description of weaving: the PSD of the tractor's and the
// implement's lateral offsets per unit of travel [m^2 / (cycles/m)]
// against spatial frequency [cycles/m] (log axis, the zero bin left out),
// drawn in dB re 1 mm^2 / (cycle/m).
Figure spatialPsdFigure(const std::string& title, const std::vector<double>& frequency_cpm,
                        const std::vector<double>& tractor_m2_cpm,
                        const std::vector<double>& implement_m2_cpm);

// Figure 6.6: target and implement lateral position [mm] against time [s],
// and below it the control voltage [V] on the same time axis.
Figure stepResponseFigure(const std::string& title, const std::vector<double>& t_s,
                          const std::vector<double>& target_y_m,
                          const std::vector<double>& implement_y_m,
                          const std::vector<double>& voltage_v);

// Figures 6.7-6.28: target and implement lateral position [mm] against
// time [s] in a crank run.
Figure crankFigure(const std::string& title, const std::vector<double>& t_s,
                   const std::vector<double>& target_y_m, const std::vector<double>& implement_y_m);

// One set of Bode points, e.g. one dead band, with its -3 dB bandwidth if
// it should be marked.
struct BodeSeries {
  std::string label;
  std::vector<metrics::BodePoint> points;
  std::optional<metrics::Bandwidth> bandwidth;
};

// Figure 6.30: gain [dB] and phase lag [deg] against frequency [Hz] on a
// log axis, with the -3 dB line. rowsim's series are drawn as lines with
// filled markers, reference series (the thesis's) as open markers alone.
// The i-th reference takes the colour of the i-th rowsim series, so pass
// them in the same order (e.g. dead band 10 mm, then 20 mm) to pair them.
// A found bandwidth is marked on both panels by a large diamond in its
// series' colour and quoted in the legend.
Figure bodeFigure(const std::string& title, const std::vector<BodeSeries>& rowsim_series,
                  const std::vector<BodeSeries>& reference_series = {});

}  // namespace rowsim::plot
