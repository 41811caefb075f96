#pragma once
// What reporting adds to a finished run's folder: the report plots (PNG and
// SVG) and report.html.

#include <filesystem>
#include <nlohmann/json.hpp>

#include "sim/run/simulation.hpp"

namespace rowsim::render {

// Plots (PNG and SVG) and report.html for a finished run.
void writeRunReport(const run::Simulation& sim, const nlohmann::json& summary,
                    const std::filesystem::path& dir);

}  // namespace rowsim::render
