#pragma once
// What rendering adds to a run's folder: video.mp4 and PNG stills while it
// runs (render.enabled), and the report plots and report.html afterwards.

#include <filesystem>
#include <memory>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/run/run_observer.hpp"
#include "sim/run/simulation.hpp"

namespace rowsim::render {

// Throws InputError before a run starts when a render setting cannot work
// (zero or odd size, unknown camera, fps out of range, ffmpeg missing).
void checkRenderSettings(const scenario::Scenario& s);

// The video and still recorder for a run, writing into `dir`.
std::vector<std::unique_ptr<run::RunObserver>> makeRenderObservers(const run::Simulation& sim,
                                                                   const std::filesystem::path& dir);

// Plots (PNG and SVG) and report.html for a finished run.
void writeRunReport(const run::Simulation& sim, const nlohmann::json& summary,
                    const std::filesystem::path& dir);

}  // namespace rowsim::render
