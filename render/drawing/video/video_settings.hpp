// Checks of a video setting that can be made before a run starts, so a bad
// render setting fails up front instead of after minutes of simulation.
#pragma once

namespace rowsim::render {

constexpr int kMinVideoFps = 1;
constexpr int kMaxVideoFps = 240;

// Throws std::invalid_argument unless width_px and height_px are positive
// and even (H.264 in yuv420p subsamples colour by 2 in each direction) and
// fps is within kMinVideoFps..kMaxVideoFps [frames/s]; throws
// std::runtime_error if no ffmpeg executable is on $PATH.
void validateVideoSettings(int width_px, int height_px, int fps);

}  // namespace rowsim::render
