#pragma once
// A run's files: summary.json, trace.csv, stations.csv, faces.csv.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <vector>

#include "sim/run/simulation.hpp"

namespace rowsim::run {

void writeTraceCsv(const Simulation& sim, const std::filesystem::path& file);
void writeStationsCsv(const std::vector<StationRow>& stations, const std::filesystem::path& file);
void writeFacesCsv(const Simulation& sim, const std::filesystem::path& file);
void writeJson(const nlohmann::json& json, const std::filesystem::path& file);

}  // namespace rowsim::run
