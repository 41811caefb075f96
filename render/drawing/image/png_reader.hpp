// Reads PNG files into RGB8 (for tests and tools that check rendered images).
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

namespace rowsim::render {

struct RgbImage {
  int width_px = 0;
  int height_px = 0;
  std::vector<std::uint8_t> rgb;  // 3 bytes a pixel (sRGB), rows top-down
};

// Reads any PNG, converted to 8-bit RGB (grey is expanded, alpha composited
// on black). Throws std::runtime_error naming the path if the file cannot
// be read or is no PNG.
RgbImage readPng(const std::filesystem::path& path);

}  // namespace rowsim::render
