#pragma once
// A run's files: summary.json, trace.csv, stations.csv, faces.csv, psd.csv.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <vector>

#include "sim/run/lateral_spectra.hpp"
#include "sim/run/simulation.hpp"

namespace rowsim::run {

void writeTraceCsv(const Simulation& sim, const std::filesystem::path& file);
void writeStationsCsv(const std::vector<StationRow>& stations, const std::filesystem::path& file);
void writeFacesCsv(const Simulation& sim, const std::filesystem::path& file);
// frequency_cpm [cycles/m], tractor_psd_mm2_m, implement_psd_mm2_m [mm^2 / (cycles/m)].
void writePsdCsv(const LateralSpectra& spectra, const std::filesystem::path& file);
void writeJson(const nlohmann::json& json, const std::filesystem::path& file);

}  // namespace rowsim::run
