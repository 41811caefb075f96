#pragma once
// Reading a measured digital elevation model with GDAL (GeoTIFF and the
// other raster formats survey and drone software write) for the part of it
// the field covers, placed in the world frame.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>

#include "sim/field/elevation_model.hpp"

namespace rowsim::field {

// Where the row lies in the raster's coordinate reference system (a
// projected CRS in metres: UTM, a national grid, a local survey grid).
struct RowPlacement {
  double origin_x_m = 0.0;   // the world origin's easting [m, raster CRS x]
  double origin_y_m = 0.0;   // the world origin's northing [m, raster CRS y]
  double heading_deg = 0.0;  // the row's direction (world +x) as an azimuth: degrees clockwise
                             // from the CRS's +y (grid north) [deg]
};

// The part of the world the field covers [m, world].
struct WorldRectangle {
  double x_min_m = 0.0;
  double x_max_m = 0.0;
  double y_min_m = 0.0;
  double y_max_m = 0.0;
};

// Reads band 1 of `file` over `field` (the pixels around it only, however
// large the raster), with its scale and offset applied. Heights are
// relative to the raster's height at the world origin, which makes z = 0
// the soil level where the row starts. Throws InputError naming `file` and
// `key` when the file cannot be read as a raster, has no georeferencing, a
// geographic CRS (degrees) or units other than metres, does not cover the
// whole field, or has no data under it.
ElevationModel readElevationRaster(const std::filesystem::path& file, const std::string& key,
                                   const RowPlacement& placement, const WorldRectangle& field);

// readElevationRaster, read once for both who ask for the same raster in a
// process (the scenario's check that it covers the field, then the run's
// field): the same file (by its path, size and modification time), the same
// placement and the same field give the model read last. Thread-safe.
std::shared_ptr<const ElevationModel> sharedElevationRaster(const std::filesystem::path& file,
                                                            const std::string& key,
                                                            const RowPlacement& placement,
                                                            const WorldRectangle& field);

// How many rasters this process has read from their files [-] (for tests).
std::int64_t elevationRastersRead();

}  // namespace rowsim::field
