#pragma once
// Small GeoTIFFs written by the tests themselves with GDAL, as survey and
// drone software write them: one Float32 band of heights, a geotransform
// and a CRS.

#include <cpl_conv.h>
#include <gdal.h>
#include <ogr_srs_api.h>

#include <array>
#include <filesystem>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace rowsim::test {

struct GeoTiff {
  int width = 0;   // pixels [-]
  int height = 0;  // pixels [-]
  // GDAL's geotransform: easting = g[0] + g[1] * column + g[2] * row, northing
  // = g[3] + g[4] * column + g[5] * row, at the pixels' corners [m].
  std::array<double, 6> geotransform{};
  int epsg = 32633;  // the CRS (0: none); 32633 is UTM zone 33N, in metres
  // Height at a pixel centre's (easting, northing) [m, raster CRS; m].
  std::function<double(double, double)> height_m;
  std::optional<double> nodata;  // the band's nodata value, if any
  std::string unit;              // the band's unit type ("" = unset)
  bool georeferenced = true;     // false: no geotransform, no CRS
};

inline void writeGeoTiff(const std::filesystem::path& file, const GeoTiff& tiff) {
  GDALAllRegister();
  GDALDriverH driver = GDALGetDriverByName("GTiff");
  if (driver == nullptr) throw std::runtime_error("GDAL has no GTiff driver");
  GDALDatasetH ds =
      GDALCreate(driver, file.c_str(), tiff.width, tiff.height, 1, GDT_Float32, nullptr);
  if (ds == nullptr) throw std::runtime_error("cannot create " + file.string());
  if (tiff.georeferenced) {
    std::array<double, 6> g = tiff.geotransform;
    GDALSetGeoTransform(ds, g.data());
    if (tiff.epsg != 0) {
      OGRSpatialReferenceH srs = OSRNewSpatialReference(nullptr);
      OSRImportFromEPSG(srs, tiff.epsg);
      char* wkt = nullptr;
      OSRExportToWkt(srs, &wkt);
      GDALSetProjection(ds, wkt);
      CPLFree(wkt);
      OSRDestroySpatialReference(srs);
    }
  }
  const auto& g = tiff.geotransform;
  std::vector<float> pixels(static_cast<std::size_t>(tiff.width) * tiff.height);
  for (int row = 0; row < tiff.height; ++row) {
    for (int column = 0; column < tiff.width; ++column) {
      const double u = column + 0.5;
      const double v = row + 0.5;
      pixels[static_cast<std::size_t>(row) * tiff.width + column] =
          static_cast<float>(tiff.height_m(g[0] + g[1] * u + g[2] * v, g[3] + g[4] * u + g[5] * v));
    }
  }
  GDALRasterBandH band = GDALGetRasterBand(ds, 1);
  if (tiff.nodata) GDALSetRasterNoDataValue(band, *tiff.nodata);
  if (!tiff.unit.empty()) GDALSetRasterUnitType(band, tiff.unit.c_str());
  const CPLErr written = GDALRasterIO(band, GF_Write, 0, 0, tiff.width, tiff.height, pixels.data(),
                                      tiff.width, tiff.height, GDT_Float32, 0, 0);
  GDALClose(ds);
  if (written != CE_None) throw std::runtime_error("cannot write " + file.string());
}

}  // namespace rowsim::test
