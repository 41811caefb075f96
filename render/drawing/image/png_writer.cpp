#include "render/drawing/image/png_writer.hpp"

#include <png.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>

namespace rowsim::render {
namespace {

// libpng reports errors by longjmp; the message is kept here for the throw.
struct PngErrorState {
  char message[256] = {};
};

void onPngError(png_structp png, png_const_charp message) {
  auto* state = static_cast<PngErrorState*>(png_get_error_ptr(png));
  std::snprintf(state->message, sizeof(state->message), "%s", message);
  png_longjmp(png, 1);
}

// Warnings (e.g. about ancillary chunks) do not spoil the image.
void onPngWarning(png_structp, png_const_charp) {}

// libpng's write sequence. Returns false, with the message in the error
// state, if libpng fails. Nothing in this frame has a destructor, so the
// longjmp back to setjmp skips none.
bool writeImage(png_structp png, png_infop info, std::FILE* file, int width_px, int height_px,
                const std::uint8_t* rgb, int compression_level) {
  if (setjmp(png_jmpbuf(png)) != 0) {
    return false;
  }
  png_init_io(png, file);
  png_set_compression_level(png, compression_level);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width_px), static_cast<png_uint_32>(height_px),
               8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_set_sRGB(png, info, PNG_sRGB_INTENT_PERCEPTUAL);
  png_write_info(png, info);
  const std::size_t row_bytes = static_cast<std::size_t>(width_px) * 3;
  for (int row = 0; row < height_px; ++row) {
    png_write_row(png, rgb + static_cast<std::size_t>(row) * row_bytes);
  }
  png_write_end(png, nullptr);
  return true;
}

}  // namespace

void writePng(const std::filesystem::path& path, int width_px, int height_px,
              const std::vector<std::uint8_t>& rgb, int compression_level) {
  if (width_px < 1 || height_px < 1) {
    throw std::invalid_argument("writePng '" + path.string() + "': size " +
                                std::to_string(width_px) + "x" + std::to_string(height_px) +
                                " px; expected at least 1x1");
  }
  const std::size_t expected_bytes =
      static_cast<std::size_t>(width_px) * static_cast<std::size_t>(height_px) * 3;
  if (rgb.size() != expected_bytes) {
    throw std::invalid_argument("writePng '" + path.string() + "': rgb has " +
                                std::to_string(rgb.size()) + " bytes; expected " +
                                std::to_string(expected_bytes) + " (width * height * 3)");
  }
  if (compression_level < 0 || compression_level > 9) {
    throw std::invalid_argument("writePng '" + path.string() + "': compression_level is " +
                                std::to_string(compression_level) + "; expected 0..9");
  }

  std::FILE* file = std::fopen(path.c_str(), "wb");
  if (file == nullptr) {
    throw std::runtime_error("writePng: cannot open '" + path.string() +
                             "' for writing: " + std::strerror(errno));
  }
  PngErrorState error;
  png_structp png =
      png_create_write_struct(PNG_LIBPNG_VER_STRING, &error, onPngError, onPngWarning);
  png_infop info = png != nullptr ? png_create_info_struct(png) : nullptr;
  const bool written = info != nullptr && writeImage(png, info, file, width_px, height_px,
                                                     rgb.data(), compression_level);
  png_destroy_write_struct(&png, &info);
  // fclose flushes, so it can be the first to see a full disk.
  const bool closed = std::fclose(file) == 0;
  if (!written) {
    throw std::runtime_error("writePng: libpng failed to write '" + path.string() +
                             "': " + (error.message[0] != '\0' ? error.message : "out of memory"));
  }
  if (!closed) {
    throw std::runtime_error("writePng: cannot finish writing '" + path.string() +
                             "': " + std::strerror(errno));
  }
}

}  // namespace rowsim::render
