#include "sim/field/elevation_raster.hpp"

#include <dlfcn.h>

#include <mutex>
#include <system_error>
#include <utility>

#include "sim/core/input_error.hpp"
#include "sim/field/terrain_module.hpp"

namespace rowsim::field {
namespace {

// The module, next to the rowsim executable (as built and as installed),
// else where this build made it (tests run from their own folders).
std::filesystem::path modulePath() {
  std::error_code error;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", error);
  if (!error && std::filesystem::exists(self.parent_path() / ROWSIM_TERRAIN_MODULE_NAME)) {
    return self.parent_path() / ROWSIM_TERRAIN_MODULE_NAME;
  }
  return ROWSIM_TERRAIN_MODULE_PATH;
}

// Opened once, on the first terrain a run reads, and kept for the process.
struct LoadedModule {
  TerrainModuleFunction read = nullptr;
  std::string problem;  // why it could not be opened
};

const LoadedModule& terrainModule() {
  static LoadedModule loaded;
  static std::once_flag opened;
  std::call_once(opened, [] {
    const std::filesystem::path path = modulePath();
    void* handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (handle == nullptr) {
      const char* why = ::dlerror();
      loaded.problem = "reading a terrain needs rowsim's GDAL module " + path.string() +
                       ", which cannot be opened (" + (why != nullptr ? why : "no reason") +
                       "); build it: cmake --build build --target rowsim_terrain_gdal";
      return;
    }
    loaded.read = reinterpret_cast<TerrainModuleFunction>(::dlsym(handle, kTerrainModuleSymbol));
    if (loaded.read == nullptr) {
      loaded.problem = path.string() + " is not rowsim's GDAL module (it has no " +
                       std::string(kTerrainModuleSymbol) + ")";
    }
  });
  return loaded;
}

}  // namespace

ElevationModel readElevationRaster(const std::filesystem::path& file, const std::string& key,
                                   const RowPlacement& placement, const WorldRectangle& field) {
  const LoadedModule& module = terrainModule();
  if (module.read == nullptr) throw InputError(file, key + ": " + module.problem);
  TerrainModuleCall call;
  call.file = &file;
  call.key = &key;
  call.placement = &placement;
  call.field = &field;
  module.read(&call);
  if (!call.model) throw InputError(file, call.problem);
  return std::move(*call.model);
}

}  // namespace rowsim::field
