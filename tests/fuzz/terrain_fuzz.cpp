// Fuzz target: the measured elevation model's reader (field.terrain, read
// with GDAL): any raster file GDAL opens, placed under a 30 x 2.4 m field.
// The input is the file. The only acceptable failure is an InputError; a
// model it accepts has a finite height everywhere over the field.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "sim/core/input_error.hpp"
#include "sim/field/elevation_raster.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::filesystem::path file = rowsim::fuzz::scratchFolder() / "terrain.tif";
  rowsim::fuzz::writeFile(file, std::string(reinterpret_cast<const char*>(data), size));
  const rowsim::field::WorldRectangle field{-5.0, 35.0, -1.2, 1.2};
  try {
    const rowsim::field::ElevationModel model =
        rowsim::field::readElevationRaster(file, "field.terrain", {}, field);
    for (double x_m = field.x_min_m; x_m <= field.x_max_m; x_m += 2.5) {
      for (double y_m = field.y_min_m; y_m <= field.y_max_m; y_m += 0.6) {
        FUZZ_REQUIRE(std::isfinite(model.height_m(x_m, y_m)));
      }
    }
  } catch (const rowsim::InputError&) {
  }
  return 0;
}
