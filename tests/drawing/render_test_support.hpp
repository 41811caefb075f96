// Pixel access and optional image dumps for the renderer tests.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "render/drawing/gl/offscreen_renderer.hpp"
#include "render/drawing/image/png_writer.hpp"

namespace rowsim::render {

using Pixel = std::array<int, 3>;  // sRGB bytes as ints, for arithmetic

inline Pixel pixelAt(const OffscreenRenderer& renderer, int column, int row) {
  const std::size_t i =
      (static_cast<std::size_t>(row) * static_cast<std::size_t>(renderer.width()) +
       static_cast<std::size_t>(column)) *
      3;
  return {renderer.rgb()[i], renderer.rgb()[i + 1], renderer.rgb()[i + 2]};
}

inline Pixel toPixel(const Rgb& linear) {
  const std::array<std::uint8_t, 3> bytes = toSrgb8(linear);
  return {bytes[0], bytes[1], bytes[2]};
}

inline int maxChannelDifference(const Pixel& a, const Pixel& b) {
  int difference = 0;
  for (std::size_t c = 0; c < 3; ++c) {
    difference = std::max(difference, std::abs(a[c] - b[c]));
  }
  return difference;
}

inline int brightness(const Pixel& p) { return p[0] + p[1] + p[2]; }

// Writes the frame to $ROWSIM_RENDER_TEST_IMAGE_DIR/<name>.png when that
// variable is set, so a person can look at what a test rendered.
inline void saveIfRequested(const OffscreenRenderer& renderer, const std::string& name) {
  if (const char* folder = std::getenv("ROWSIM_RENDER_TEST_IMAGE_DIR")) {
    writePng(std::filesystem::path(folder) / (name + ".png"), renderer.width(), renderer.height(),
             renderer.rgb());
  }
}

}  // namespace rowsim::render
