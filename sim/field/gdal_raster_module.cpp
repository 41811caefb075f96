// rowsim's GDAL module (rowsim_terrain_gdal.so): the measured elevation
// model's reader, in a shared module of its own that sim/field/
// elevation_raster.cpp opens only when a scenario names field.terrain, so
// that no other run loads GDAL's hundred libraries (docs/performance.md).
#include <cpl_error.h>
#include <gdal.h>
#include <ogr_srs_api.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <memory>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "sim/core/file_kind.hpp"
#include "sim/core/units.hpp"
#include "sim/field/terrain_module.hpp"

namespace rowsim::field {
namespace {

// The most pixels read at once (a 512 MiB window of doubles): a field's
// bounding box in any raster of 1 cm or coarser pixels stays well below it.
constexpr double kMaxWindowPixels = 67108864.0;  // 2^26

// GDAL reports errors through a handler (by default, to stderr) and keeps
// the last message; rowsim puts that message into its own error instead.
class QuietGdal {
 public:
  QuietGdal() {
    static std::once_flag registered;
    std::call_once(registered, [] { GDALAllRegister(); });
    CPLPushErrorHandler(CPLQuietErrorHandler);
    CPLErrorReset();
  }
  ~QuietGdal() { CPLPopErrorHandler(); }
  QuietGdal(const QuietGdal&) = delete;
  QuietGdal& operator=(const QuietGdal&) = delete;

  static std::string lastMessage() {
    const char* message = CPLGetLastErrorMsg();
    return message != nullptr && *message != '\0' ? message : "no reason given";
  }
};

struct DatasetCloser {
  void operator()(void* dataset) const { GDALClose(dataset); }
};
using Dataset = std::unique_ptr<void, DatasetCloser>;

// An affine map of the plane: (u, v) -> (a0 + a1 u + a2 v, b0 + b1 u + b2 v),
// GDAL's geotransform layout.
using Affine = std::array<double, 6>;

std::array<double, 2> apply(const Affine& m, double u, double v) {
  return {m[0] + m[1] * u + m[2] * v, m[3] + m[4] * u + m[5] * v};
}

Affine compose(const Affine& outer, const Affine& inner) {
  const auto [o0, o1] = apply(outer, inner[0], inner[3]);
  return {o0, outer[1] * inner[1] + outer[2] * inner[4], outer[1] * inner[2] + outer[2] * inner[5],
          o1, outer[4] * inner[1] + outer[5] * inner[4], outer[4] * inner[2] + outer[5] * inner[5]};
}

Affine invert(const Affine& m) {
  const double det = m[1] * m[5] - m[2] * m[4];
  const double i1 = m[5] / det;
  const double i2 = -m[2] / det;
  const double i4 = -m[4] / det;
  const double i5 = m[1] / det;
  return {-(i1 * m[0] + i2 * m[3]), i1, i2, -(i4 * m[0] + i5 * m[3]), i4, i5};
}

bool isMetres(const std::string& unit) {
  return unit.empty() || unit == "m" || unit == "metre" || unit == "meter" || unit == "metres" ||
         unit == "meters";
}

std::string range(double lo, double hi) {
  std::ostringstream out;
  out.precision(12);
  out << lo << " to " << hi;
  return out.str();
}

// Heights of land on Earth [m]: the Dead Sea shore lies 430 m below sea
// level, Everest's summit 8849 m above it; a pixel beyond is no field's.
constexpr double kLowestLand_m = -500.0;
constexpr double kHighestLand_m = 9000.0;

// What is wrong with the file, as the module's caller reports it.
class RasterProblem : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

ElevationModel readWithGdal(const std::filesystem::path& file, const std::string& key,
                            const RowPlacement& placement, const WorldRectangle& field) {
  const auto fail = [&](const std::string& what) { throw RasterProblem(key + ": " + what); };
  if (const std::string problem = notARegularFile(file); !problem.empty()) {
    fail(problem);
  }

  const QuietGdal gdal;
  const Dataset dataset(
      GDALOpenEx(file.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY, nullptr, nullptr, nullptr));
  if (!dataset) fail("cannot be read as a raster (GDAL: " + QuietGdal::lastMessage() + ")");
  GDALDatasetH ds = dataset.get();
  const int width = GDALGetRasterXSize(ds);
  const int height = GDALGetRasterYSize(ds);
  if (GDALGetRasterCount(ds) < 1 || width < 2 || height < 2) {
    fail("needs a band of at least 2 x 2 pixels; it has " + std::to_string(GDALGetRasterCount(ds)) +
         " bands of " + std::to_string(width) + " x " + std::to_string(height));
  }

  Affine pixel_to_crs{};
  if (GDALGetGeoTransform(ds, pixel_to_crs.data()) != CE_None) {
    fail("has no georeferencing (no geotransform): rowsim cannot tell where its pixels lie");
  }
  const double pixel_area = pixel_to_crs[1] * pixel_to_crs[5] - pixel_to_crs[2] * pixel_to_crs[4];
  if (!std::all_of(pixel_to_crs.begin(), pixel_to_crs.end(),
                   [](double term) { return std::isfinite(term); }) ||
      !std::isnormal(pixel_area)) {
    std::ostringstream problem;
    problem << "its geotransform is degenerate (origin " << pixel_to_crs[0] << ", "
            << pixel_to_crs[3] << "; pixel " << pixel_to_crs[1] << ", " << pixel_to_crs[2] << ", "
            << pixel_to_crs[4] << ", " << pixel_to_crs[5]
            << "): it needs finite terms and pixels of a finite, non-zero area";
    fail(problem.str());
  }
  // A raster without a CRS is taken as a local grid in metres.
  if (OGRSpatialReferenceH crs = GDALGetSpatialRef(ds)) {
    if (OSRIsGeographic(crs) != 0) {
      fail(
          "its coordinate system is geographic (degrees of latitude and longitude); rowsim needs "
          "a projected CRS in metres: reproject it first, e.g. gdalwarp -t_srs EPSG:326NN (the "
          "UTM zone of the field)");
    }
    char* unit_name = nullptr;
    const double metres_per_unit = OSRGetLinearUnits(crs, &unit_name);
    if (std::abs(metres_per_unit - 1.0) > 1e-12) {
      fail(std::string("its coordinate system's unit is ") +
           (unit_name != nullptr ? unit_name : "not the metre") + " (" +
           std::to_string(metres_per_unit) +
           " m); field.terrain_origin_x_m and _y_m are in metres: reproject it to a CRS in "
           "metres first (gdalwarp -t_srs)");
    }
  }
  GDALRasterBandH band = GDALGetRasterBand(ds, 1);
  const char* unit_type = GDALGetRasterUnitType(band);
  if (!isMetres(unit_type != nullptr ? unit_type : "")) {
    fail(std::string("its heights are in '") + unit_type +
         "'; rowsim needs metres (gdal_calc.py can convert them)");
  }

  // World (x forward along the row, y left) -> CRS: the row's azimuth turns
  // world +x to (sin, cos) in (easting, northing), and +y, a quarter turn
  // anticlockwise from it, to (-cos, sin).
  const double azimuth_rad = placement.heading_deg * kRadPerDeg;
  const double s = std::sin(azimuth_rad);
  const double c = std::cos(azimuth_rad);
  const Affine world_to_crs{placement.origin_x_m, s, -c, placement.origin_y_m, c, s};
  // GDAL's pixel coordinates count from the pixels' outer corner: a
  // pixel's centre lies half a pixel in.
  const Affine crs_to_centre = compose(Affine{-0.5, 1, 0, -0.5, 0, 1}, invert(pixel_to_crs));
  const Affine world_to_centre = compose(crs_to_centre, world_to_crs);

  const std::array<std::array<double, 2>, 4> corners_world{{{field.x_min_m, field.y_min_m},
                                                            {field.x_max_m, field.y_min_m},
                                                            {field.x_min_m, field.y_max_m},
                                                            {field.x_max_m, field.y_max_m}}};
  double column_lo = std::numeric_limits<double>::infinity();
  double column_hi = -column_lo;
  double row_lo = column_lo;
  double row_hi = -column_lo;
  double east_lo = column_lo;
  double east_hi = -column_lo;
  double north_lo = column_lo;
  double north_hi = -column_lo;
  for (const auto& [x_m, y_m] : corners_world) {
    const auto [column, row] = apply(world_to_centre, x_m, y_m);
    const auto [east, north] = apply(world_to_crs, x_m, y_m);
    column_lo = std::min(column_lo, column);
    column_hi = std::max(column_hi, column);
    row_lo = std::min(row_lo, row);
    row_hi = std::max(row_hi, row);
    east_lo = std::min(east_lo, east);
    east_hi = std::max(east_hi, east);
    north_lo = std::min(north_lo, north);
    north_hi = std::max(north_hi, north);
  }
  // Pixels so small that the field's corners overflow to infinite (or NaN)
  // pixel numbers: no window of them can be read.
  if (!std::isfinite(column_lo) || !std::isfinite(column_hi) || !std::isfinite(row_lo) ||
      !std::isfinite(row_hi)) {
    fail(
        "its pixels are too small for the field: the field's corners fall at no finite pixel "
        "(columns " +
        range(column_lo, column_hi) + ", rows " + range(row_lo, row_hi) +
        "); resample it coarser first (gdalwarp -tr)");
  }
  // Half a pixel beyond the outermost centres the raster's values hold
  // (its pixels' area); a field reaching further is not covered.
  const double edge_column = width - 0.5;
  const double edge_row = height - 0.5;
  if (column_lo < -0.5 || row_lo < -0.5 || column_hi > edge_column || row_hi > edge_row) {
    double raster_east_lo = std::numeric_limits<double>::infinity();
    double raster_east_hi = -raster_east_lo;
    double raster_north_lo = raster_east_lo;
    double raster_north_hi = -raster_east_lo;
    for (const auto& [u, v] : std::array<std::array<double, 2>, 4>{
             {{0.0, 0.0}, {1.0 * width, 0.0}, {0.0, 1.0 * height}, {1.0 * width, 1.0 * height}}}) {
      const auto [east, north] = apply(pixel_to_crs, u, v);
      raster_east_lo = std::min(raster_east_lo, east);
      raster_east_hi = std::max(raster_east_hi, east);
      raster_north_lo = std::min(raster_north_lo, north);
      raster_north_hi = std::max(raster_north_hi, north);
    }
    const bool disjoint =
        column_hi < -0.5 || row_hi < -0.5 || column_lo > edge_column || row_lo > edge_row;
    std::ostringstream problem;
    problem << (disjoint ? "does not overlap the run" : "covers only part of the run")
            << ": the field (x " << range(field.x_min_m, field.x_max_m) << " m, y "
            << range(field.y_min_m, field.y_max_m)
            << " m, placed by field.terrain_origin_x_m, _y_m and field.terrain_heading_deg) spans "
               "easting "
            << range(east_lo, east_hi) << ", northing " << range(north_lo, north_hi)
            << " in the raster's CRS; the raster covers easting "
            << range(raster_east_lo, raster_east_hi) << ", northing "
            << range(raster_north_lo, raster_north_hi);
    fail(problem.str());
  }

  // The window of pixels around the field, at least 2 x 2.
  const auto window = [](double lo, double hi, int size) {
    int first = std::clamp(static_cast<int>(std::floor(lo)), 0, size - 1);
    int last = std::clamp(static_cast<int>(std::ceil(hi)), 0, size - 1);
    if (last == first) (last < size - 1 ? last : first) += last < size - 1 ? 1 : -1;
    return std::array<int, 2>{first, last};
  };
  const auto [first_column, last_column] = window(column_lo, column_hi, width);
  const auto [first_row, last_row] = window(row_lo, row_hi, height);
  const int columns = last_column - first_column + 1;
  const int rows = last_row - first_row + 1;
  if (static_cast<double>(columns) * rows > kMaxWindowPixels) {
    fail("the field covers " + std::to_string(columns) + " x " + std::to_string(rows) +
         " of its pixels, more than rowsim reads at once (2^26); resample it coarser first "
         "(gdalwarp -tr, 0.01 m is finer than the tyres feel)");
  }
  std::vector<double> raw(static_cast<std::size_t>(columns) * rows);
  if (GDALRasterIO(band, GF_Read, first_column, first_row, columns, rows, raw.data(), columns, rows,
                   GDT_Float64, 0, 0) != CE_None) {
    fail("its pixels could not be read (GDAL: " + QuietGdal::lastMessage() + ")");
  }
  int has_nodata = 0;
  const double nodata = GDALGetRasterNoDataValue(band, &has_nodata);
  const double scale = GDALGetRasterScale(band, nullptr);
  const double offset = GDALGetRasterOffset(band, nullptr);

  PixelPlacement world_to_pixel{
      world_to_centre[0] - first_column, world_to_centre[1], world_to_centre[2],
      world_to_centre[3] - first_row,    world_to_centre[4], world_to_centre[5]};
  // A pixel without data is harmless unless a lookup under the field uses
  // it: its centre within a pixel (and a half) of the field.
  const Affine centre_to_world = invert(world_to_centre);
  const double pixel_m = std::max(std::hypot(pixel_to_crs[1], pixel_to_crs[4]),
                                  std::hypot(pixel_to_crs[2], pixel_to_crs[5]));
  const double margin_m = 1.5 * pixel_m;
  std::vector<float> relative_m(raw.size());
  std::vector<std::size_t> missing;
  for (std::size_t i = 0; i < raw.size(); ++i) {
    const bool is_nodata = has_nodata != 0 && raw[i] == nodata;
    const double height_m = raw[i] * scale + offset;
    const bool is_height = !is_nodata && std::isfinite(height_m);
    const bool on_earth = height_m >= kLowestLand_m && height_m <= kHighestLand_m;
    if (is_height && on_earth) {
      raw[i] = height_m;
      continue;
    }
    const int column = first_column + static_cast<int>(i % static_cast<std::size_t>(columns));
    const int row = first_row + static_cast<int>(i / static_cast<std::size_t>(columns));
    const auto [x_m, y_m] = apply(centre_to_world, column, row);
    if (x_m >= field.x_min_m - margin_m && x_m <= field.x_max_m + margin_m &&
        y_m >= field.y_min_m - margin_m && y_m <= field.y_max_m + margin_m) {
      const auto [east, north] = apply(world_to_crs, x_m, y_m);
      std::ostringstream problem;
      problem.precision(12);
      if (is_height) {
        problem << "has a height of " << height_m << " m";
      } else {
        problem << "has no data (" << (is_nodata ? "its nodata value" : "not a number") << ")";
      }
      problem << " at pixel column " << column << ", row " << row << " (easting " << east
              << ", northing " << north << "; world x " << x_m << " m, y " << y_m
              << " m), under the field: "
              << (is_height ? "land lies between -500 and 9000 m (a wrong scale, or a bad pixel?)"
                            : "fill the hole first (gdal_fillnodata.py)");
      fail(problem.str());
    }
    missing.push_back(i);
  }
  // Heights relative to the origin's: unused pixels without data take it.
  for (const std::size_t i : missing) raw[i] = 0.0;
  std::vector<float> as_float(raw.begin(), raw.end());
  const double origin_m =
      ElevationModel(columns, rows, as_float, world_to_pixel).height_m(0.0, 0.0);
  for (const std::size_t i : missing) raw[i] = origin_m;
  for (std::size_t i = 0; i < raw.size(); ++i)
    relative_m[i] = static_cast<float>(raw[i] - origin_m);
  return ElevationModel(columns, rows, std::move(relative_m), world_to_pixel);
}

}  // namespace
}  // namespace rowsim::field

extern "C" void rowsim_read_elevation_raster(rowsim::field::TerrainModuleCall* call) noexcept {
  try {
    call->model.emplace(
        rowsim::field::readWithGdal(*call->file, *call->key, *call->placement, *call->field));
  } catch (const rowsim::field::RasterProblem& e) {
    call->problem = e.what();
  } catch (const std::exception& e) {
    call->problem = *call->key + ": could not be read: " + e.what();
  }
}
