#include "sim/field/elevation_raster.hpp"

#include <dlfcn.h>

#include <atomic>
#include <mutex>
#include <optional>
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

namespace {

std::atomic<std::int64_t> rasters_read{0};

// What identifies a raster read: the file as it is now, where the row lies
// in it and the field's extent.
struct RasterRead {
  std::filesystem::path file;
  std::uintmax_t size = 0;
  std::filesystem::file_time_type modified;
  RowPlacement placement;
  WorldRectangle field;

  bool operator==(const RasterRead& o) const {
    return file == o.file && size == o.size && modified == o.modified &&
           placement.origin_x_m == o.placement.origin_x_m &&
           placement.origin_y_m == o.placement.origin_y_m &&
           placement.heading_deg == o.placement.heading_deg && field.x_min_m == o.field.x_min_m &&
           field.x_max_m == o.field.x_max_m && field.y_min_m == o.field.y_min_m &&
           field.y_max_m == o.field.y_max_m;
  }
};

}  // namespace

std::shared_ptr<const ElevationModel> sharedElevationRaster(const std::filesystem::path& file,
                                                            const std::string& key,
                                                            const RowPlacement& placement,
                                                            const WorldRectangle& field) {
  static std::mutex guard;
  static std::optional<RasterRead> last_read;
  static std::shared_ptr<const ElevationModel> last_model;
  std::error_code size_error;
  std::error_code time_error;
  RasterRead read{std::filesystem::absolute(file), std::filesystem::file_size(file, size_error),
                  std::filesystem::last_write_time(file, time_error), placement, field};
  if (size_error || time_error) {
    // Not a file to identify (missing, unreadable): readElevationRaster says why.
    ++rasters_read;
    return std::make_shared<const ElevationModel>(readElevationRaster(file, key, placement, field));
  }
  const std::lock_guard<std::mutex> lock(guard);
  if (!last_read || !(*last_read == read)) {
    ++rasters_read;
    last_model =
        std::make_shared<const ElevationModel>(readElevationRaster(file, key, placement, field));
    last_read = read;
  }
  return last_model;
}

std::int64_t elevationRastersRead() { return rasters_read; }

}  // namespace rowsim::field
