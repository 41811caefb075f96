#include "render/drawing/video/video_settings.hpp"

#include <stdexcept>
#include <string>

#include "sim/process/executable_search.hpp"

namespace rowsim::render {

void validateVideoSettings(int width_px, int height_px, int fps) {
  const auto positiveEven = [](int size) { return size > 0 && size % 2 == 0; };
  if (!positiveEven(width_px) || !positiveEven(height_px)) {
    throw std::invalid_argument("video size " + std::to_string(width_px) + "x" +
                                std::to_string(height_px) +
                                " px is invalid; expected positive, even width and height "
                                "(H.264 yuv420p halves the colour resolution)");
  }
  if (fps < kMinVideoFps || fps > kMaxVideoFps) {
    throw std::invalid_argument("video fps is " + std::to_string(fps) + "; expected " +
                                std::to_string(kMinVideoFps) + ".." + std::to_string(kMaxVideoFps) +
                                " frames/s");
  }
  if (!findExecutable("ffmpeg")) {
    throw std::runtime_error(
        "ffmpeg was not found on PATH; videos need it (Debian package 'ffmpeg', with libx264)");
  }
}

}  // namespace rowsim::render
