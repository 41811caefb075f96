#pragma once
// The weave as the thesis's field survey described it (chapter 2): the
// PSD, per unit of travel distance, of the tractor's lateral offset from
// its nominal line and of the implement's (the sensor's) from the target
// line, over the measured run; and per band of spatial frequency, the
// share of the tractor's lateral mean square (its variance with its
// offset, which the implement must cancel too) that the implement removes.

#include <nlohmann/json.hpp>
#include <optional>
#include <vector>

#include "sim/metrics/spatial_psd.hpp"

namespace rowsim::run {

class Simulation;

struct LateralSpectra {
  metrics::WelchSettings settings;
  metrics::SpatialPsd tractor;    // [m^2 / (cycles/m)]
  metrics::SpatialPsd implement;  // [m^2 / (cycles/m)]
};

// Bands of spatial frequency [cycles/m]: the driver's slow drift, the
// weave, the faster steering corrections, the soil's roughness.
// The lowest holds what varies over more than about 7 m of travel.
inline const std::vector<std::pair<double, double>> kSpatialBands_cpm = {
    {0.0, 0.15}, {0.15, 0.5}, {0.5, 1.0}, {1.0, 2.0}, {2.0, 5.0}, {5.0, 25.0}};

// A field run's spectra from its trace; none for a rig run or a measured
// run shorter than one Welch segment (10.24 m).
std::optional<LateralSpectra> lateralSpectra(const Simulation& sim);

// summary.json's `lateral_psd`: the method, and per band the two mean
// squares [mm^2] and the share removed (1 - implement / tractor).
nlohmann::json spectraSummary(const LateralSpectra& spectra);

}  // namespace rowsim::run
