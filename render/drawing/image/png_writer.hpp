// Writes RGB8 images (e.g. rendered frames) as PNG files with libpng.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

namespace rowsim::render {

// Writes `rgb` (3 bytes a pixel, rows top-down, sRGB) as an 8-bit RGB PNG
// tagged sRGB. compression_level is zlib's 0 (none) .. 9 (smallest, slowest);
// 1-3 are several times faster than the default 6 for little larger files.
// Throws std::invalid_argument for a size < 1 px, an rgb buffer that is not
// width * height * 3 bytes or a level outside 0..9, and std::runtime_error,
// naming the path, if the file cannot be written.
void writePng(const std::filesystem::path& path, int width_px, int height_px,
              const std::vector<std::uint8_t>& rgb, int compression_level = 3);

}  // namespace rowsim::render
