#pragma once
// What drawing adds to a run's folder while it runs (render.enabled):
// video.mp4 and PNG stills.

#include <filesystem>
#include <memory>
#include <vector>

#include "sim/run/run_observer.hpp"
#include "sim/run/simulation.hpp"

namespace rowsim::render {

// PNG compression for stills: level 3 is a fraction of the default's cost
// for a file a few percent larger (platform notes).
inline constexpr int kStillCompression = 3;

// Throws InputError before a run starts when a render setting cannot work
// (zero or odd size, unknown camera, fps out of range, ffmpeg missing).
void checkRenderSettings(const scenario::Scenario& s);

// The video and still recorder for a run, writing into `dir`.
std::vector<std::unique_ptr<run::RunObserver>> makeRenderObservers(
    const run::Simulation& sim, const std::filesystem::path& dir);

}  // namespace rowsim::render
