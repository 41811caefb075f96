#pragma once
// The call between rowsim and its GDAL module (rowsim_terrain_gdal.so,
// sim/field/gdal_raster_module.cpp): one C function, so that it is found by
// name with dlsym, taking a struct that both sides build from this header.
// Nothing is thrown across: a file the module refuses comes back as text.

#include <filesystem>
#include <optional>
#include <string>

#include "sim/field/elevation_model.hpp"
#include "sim/field/elevation_raster.hpp"

namespace rowsim::field {

struct TerrainModuleCall {
  // What to read: the arguments of readElevationRaster.
  const std::filesystem::path* file = nullptr;
  const std::string* key = nullptr;
  const RowPlacement* placement = nullptr;
  const WorldRectangle* field = nullptr;
  // What came of it: the model, or what is wrong with the file ("KEY: ...").
  std::optional<ElevationModel> model;
  std::string problem;
};

// The module's one symbol.
inline constexpr const char* kTerrainModuleSymbol = "rowsim_read_elevation_raster";
using TerrainModuleFunction = void (*)(TerrainModuleCall*) noexcept;

}  // namespace rowsim::field
