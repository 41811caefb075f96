#include "render/drawing/image/png_reader.hpp"

#include <png.h>

#include <stdexcept>
#include <string>

namespace rowsim::render {

RgbImage readPng(const std::filesystem::path& path) {
  // libpng's simplified API: it handles its own errors (no longjmp here) and
  // converts every PNG colour type to the format asked for.
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (png_image_begin_read_from_file(&image, path.c_str()) == 0) {
    throw std::runtime_error("readPng: cannot read '" + path.string() + "': " + image.message);
  }
  image.format = PNG_FORMAT_RGB;
  RgbImage result;
  result.width_px = static_cast<int>(image.width);
  result.height_px = static_cast<int>(image.height);
  result.rgb.resize(PNG_IMAGE_SIZE(image));
  if (png_image_finish_read(&image, nullptr, result.rgb.data(), 0, nullptr) == 0) {
    const std::string message = image.message;
    png_image_free(&image);
    throw std::runtime_error("readPng: cannot decode '" + path.string() + "': " + message);
  }
  return result;
}

}  // namespace rowsim::render
