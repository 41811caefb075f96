#include "sim/run/lateral_spectra.hpp"

#include <sstream>

#include "sim/run/simulation.hpp"

namespace rowsim::run {

std::optional<LateralSpectra> lateralSpectra(const Simulation& sim) {
  if (sim.stage().stations() == nullptr) return std::nullopt;
  const double run_length_m = sim.scenario().tractor.run_length_m;
  std::vector<double> distance_m, tractor_m, implement_m;
  for (const TraceRow& row : sim.trace()) {
    // The measured run only (the first trace row, at t = 0, says 0 too).
    if (row.distance_m <= 0.0 || row.distance_m > run_length_m) continue;
    // Travel is monotonic but may pause (a trace row at rest): keep one.
    if (!distance_m.empty() && row.distance_m <= distance_m.back()) continue;
    distance_m.push_back(row.distance_m);
    tractor_m.push_back(row.tractor_y_m - row.tractor_nominal_y_m);
    implement_m.push_back(row.implement_y_m - row.target_y_m);
  }
  LateralSpectra spectra;
  if (distance_m.size() < 2 ||
      distance_m.back() - distance_m.front() < spectra.settings.segment_m) {
    return std::nullopt;
  }
  spectra.tractor = metrics::welchPsd(distance_m, tractor_m, spectra.settings);
  spectra.implement = metrics::welchPsd(distance_m, implement_m, spectra.settings);
  return spectra;
}

nlohmann::json spectraSummary(const LateralSpectra& spectra) {
  nlohmann::json out;
  std::ostringstream method;
  method << "Welch: resampled every " << spectra.settings.spacing_m
         << " m of travel, Hann-windowed segments of " << spectra.settings.segment_m
         << " m overlapping by half, the mean kept (an offset is a deviation too); one-sided";
  out["method"] = method.str();
  out["segments"] = spectra.tractor.segments;
  out["resolution_cpm"] = spectra.tractor.resolution_cpm;
  out["bands"] = nlohmann::json::array();
  for (const auto& [from, to] : kSpatialBands_cpm) {
    const double tractor_mm2 = 1e6 * metrics::bandVariance(spectra.tractor, from, to);
    const double implement_mm2 = 1e6 * metrics::bandVariance(spectra.implement, from, to);
    out["bands"].push_back(
        {{"from_cpm", from},
         {"to_cpm", to},
         {"tractor_mean_square_mm2", tractor_mm2},
         {"implement_mean_square_mm2", implement_mm2},
         {"removed_fraction", tractor_mm2 > 0.0 ? nlohmann::json(1.0 - implement_mm2 / tractor_mm2)
                                                : nlohmann::json(nullptr)}});
  }
  return out;
}

}  // namespace rowsim::run
