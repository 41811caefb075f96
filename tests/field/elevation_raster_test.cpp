// A measured elevation model read with GDAL (field.terrain): GeoTIFFs made
// here, a tilted plane at a known place and heading, read back in the world
// frame; and the rasters rowsim must refuse, each with its reason.

#include "sim/field/elevation_raster.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>

#include "sim/core/input_error.hpp"
#include "sim/core/units.hpp"
#include "tests/field/geotiff_writer.hpp"
#include "tests/support/temp_folder_test.hpp"

namespace rowsim::field {
namespace {

constexpr double kOriginEast_m = 500000.0;  // a place in UTM zone 33N
constexpr double kOriginNorth_m = 5300000.0;
constexpr double kHeading_deg = 30.0;  // the row runs north-north-east
const WorldRectangle kField{0.0, 30.0, -1.2, 1.2};

// A plane 250 m above the datum rising 2 % to the east and falling 1 % to
// the north [m].
double plane_m(double east_m, double north_m) {
  return 250.0 + 0.02 * (east_m - kOriginEast_m) - 0.01 * (north_m - kOriginNorth_m);
}

// North-up, 0.25 m pixels, from 20 m west and 40 m north of the origin.
test::GeoTiff planeTiff() {
  test::GeoTiff tiff;
  tiff.width = 240;
  tiff.height = 200;
  tiff.geotransform = {kOriginEast_m - 20.0, 0.25, 0.0, kOriginNorth_m + 40.0, 0.0, -0.25};
  tiff.height_m = plane_m;
  return tiff;
}

class ElevationRaster : public test::TempFolderTest {
 protected:
  std::filesystem::path writeTiff(const test::GeoTiff& tiff) {
    const std::filesystem::path file = dir_ / "dem.tif";
    test::writeGeoTiff(file, tiff);
    return file;
  }

  // The error reading `file` at the test's placement, or "" if it reads.
  static std::string errorOf(const std::filesystem::path& file,
                             const RowPlacement& placement = {kOriginEast_m, kOriginNorth_m,
                                                              kHeading_deg}) {
    try {
      readElevationRaster(file, "field.terrain", placement, kField);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }
};

TEST_F(ElevationRaster, APlaneIsReadBackInTheWorldFrameRelativeToTheOrigin) {
  const ElevationModel dem =
      readElevationRaster(writeTiff(planeTiff()), "field.terrain",
                          {kOriginEast_m, kOriginNorth_m, kHeading_deg}, kField);
  // Only the pixels around the field are held: its 30 m x 2.4 m at 30
  // degrees spans about 16 x 27 m, 65 x 110 pixels.
  EXPECT_LT(dem.columns() * dem.rows(), 90 * 130);
  const double s = std::sin(kHeading_deg * kRadPerDeg);
  const double c = std::cos(kHeading_deg * kRadPerDeg);
  // Bilinear interpolation is exact on a plane; the raster's Float32
  // heights round 250 m to 15 um.
  constexpr double kFloat32_m = 1e-4;
  for (double x_m = 0.0; x_m <= 30.0; x_m += 1.7) {
    for (double y_m = -1.2; y_m <= 1.2; y_m += 0.3) {
      const double east_m = kOriginEast_m + x_m * s - y_m * c;
      const double north_m = kOriginNorth_m + x_m * c + y_m * s;
      EXPECT_NEAR(dem.height_m(x_m, y_m), plane_m(east_m, north_m) - 250.0, kFloat32_m)
          << "x " << x_m << " y " << y_m;
    }
  }
  EXPECT_NEAR(dem.height_m(0.0, 0.0), 0.0, kFloat32_m);
  // Along the row the plane rises 0.02 sin 30 - 0.01 cos 30 = 0.13 %.
  EXPECT_NEAR(dem.height_m(30.0, 0.0), 30.0 * (0.02 * s - 0.01 * c), kFloat32_m);
}

TEST_F(ElevationRaster, TheScenariosCheckAndTheRunsFieldShareOneRead) {
  const std::filesystem::path file = writeTiff(planeTiff());
  const RowPlacement placement{kOriginEast_m, kOriginNorth_m, kHeading_deg};
  const std::int64_t before = elevationRastersRead();
  const auto checked = sharedElevationRaster(file, "field.terrain", placement, kField);
  const auto run = sharedElevationRaster(file, "field.terrain", placement, kField);
  EXPECT_EQ(elevationRastersRead(), before + 1);
  EXPECT_EQ(checked.get(), run.get());
  // Another placement or field is another read.
  const auto turned =
      sharedElevationRaster(file, "field.terrain", {kOriginEast_m, kOriginNorth_m, 31.0}, kField);
  EXPECT_EQ(elevationRastersRead(), before + 2);
  EXPECT_NE(turned->height_m(30.0, 0.0), run->height_m(30.0, 0.0));
  // A file written anew (another size or time) is read again.
  test::GeoTiff taller = planeTiff();
  taller.height = 210;
  writeTiff(taller);
  sharedElevationRaster(file, "field.terrain", placement, kField);
  EXPECT_EQ(elevationRastersRead(), before + 3);
}

TEST_F(ElevationRaster, ARotatedRasterIsPlacedByItsGeotransform) {
  test::GeoTiff tiff = planeTiff();
  // Pixels turned 90 degrees: columns run south, rows run east.
  tiff.width = 200;
  tiff.height = 240;
  tiff.geotransform = {kOriginEast_m - 20.0, 0.0, 0.25, kOriginNorth_m + 40.0, -0.25, 0.0};
  const ElevationModel dem = readElevationRaster(writeTiff(tiff), "field.terrain",
                                                 {kOriginEast_m, kOriginNorth_m, 90.0}, kField);
  // Heading east: world +x is east, +y north.
  EXPECT_NEAR(dem.height_m(10.0, 0.0), 0.2, 1e-4);
  EXPECT_NEAR(dem.height_m(0.0, 1.0), -0.01, 1e-4);
}

// One pixel of 1e308 m under the field gave an implement RMS of 228 mm:
// heights beyond the Earth's land (-500 to 9000 m) are refused by pixel.
TEST_F(ElevationRaster, AHeightNoLandHasUnderTheFieldIsRefusedByPixel) {
  test::GeoTiff tiff = planeTiff();
  tiff.height_m = [](double east_m, double north_m) {
    const double x_m = 10.0;
    const double east_at_m = kOriginEast_m + x_m * std::sin(kHeading_deg * kRadPerDeg);
    const double north_at_m = kOriginNorth_m + x_m * std::cos(kHeading_deg * kRadPerDeg);
    return std::hypot(east_m - east_at_m, north_m - north_at_m) < 0.2 ? 1e6
                                                                      : plane_m(east_m, north_m);
  };
  const std::string error = errorOf(writeTiff(tiff));
  EXPECT_NE(error.find("field.terrain: has a height of 1000000 m at pixel column"),
            std::string::npos)
      << error;
  EXPECT_NE(error.find("between -500 and 9000 m"), std::string::npos) << error;
}

TEST_F(ElevationRaster, NodataAwayFromTheFieldIsHarmlessAndUnderItIsRefused) {
  test::GeoTiff tiff = planeTiff();
  tiff.nodata = -9999.0;
  // A hole far west of the field.
  tiff.height_m = [](double east_m, double north_m) {
    return east_m < kOriginEast_m - 15.0 ? -9999.0 : plane_m(east_m, north_m);
  };
  EXPECT_EQ(errorOf(writeTiff(tiff)), "");
  // A hole 10 m up the row.
  tiff.height_m = [](double east_m, double north_m) {
    const double x_m = 10.0;
    const double hole_east_m = kOriginEast_m + x_m * std::sin(kHeading_deg * kRadPerDeg);
    const double hole_north_m = kOriginNorth_m + x_m * std::cos(kHeading_deg * kRadPerDeg);
    return std::hypot(east_m - hole_east_m, north_m - hole_north_m) < 0.5
               ? -9999.0
               : plane_m(east_m, north_m);
  };
  const std::string error = errorOf(writeTiff(tiff));
  EXPECT_NE(error.find("field.terrain: has no data (its nodata value)"), std::string::npos)
      << error;
  EXPECT_NE(error.find("under the field"), std::string::npos) << error;
}

TEST_F(ElevationRaster, RefusesWhatItCannotPlaceInMetres) {
  const std::filesystem::path missing = dir_ / "no_such.tif";
  EXPECT_EQ(errorOf(missing), missing.string() + ": field.terrain: no such file");

  const std::filesystem::path text = dir_ / "notes.tif";
  std::ofstream(text) << "not a raster\n";
  EXPECT_NE(errorOf(text).find("cannot be read as a raster"), std::string::npos) << errorOf(text);

  test::GeoTiff degrees = planeTiff();
  degrees.epsg = 4326;
  degrees.geotransform = {16.0, 1e-6, 0.0, 47.8, 0.0, -1e-6};
  const std::string geographic = errorOf(writeTiff(degrees), {16.0001, 47.7999, 30.0});
  EXPECT_NE(geographic.find("geographic (degrees"), std::string::npos) << geographic;

  test::GeoTiff feet = planeTiff();
  feet.epsg = 2227;  // California zone 3, US survey feet
  const std::string us_feet = errorOf(writeTiff(feet));
  EXPECT_NE(us_feet.find("unit is US survey foot"), std::string::npos) << us_feet;

  test::GeoTiff unreferenced = planeTiff();
  unreferenced.georeferenced = false;
  EXPECT_NE(errorOf(writeTiff(unreferenced)).find("has no georeferencing"), std::string::npos);

  test::GeoTiff height_in_feet = planeTiff();
  height_in_feet.unit = "ft";
  EXPECT_NE(errorOf(writeTiff(height_in_feet)).find("its heights are in 'ft'"), std::string::npos);
}

// Found by fuzz_terrain: a pixel 1.3e-310 m wide (a subnormal number) put
// the field's corners at infinite pixel numbers, and the window's int
// conversion was undefined behaviour. A geotransform must have finite terms
// and pixels of a normal, non-zero area.
TEST_F(ElevationRaster, RefusesAGeotransformOfSubnormalOrInfinitePixels) {
  for (const std::array<double, 6>& geotransform :
       {std::array<double, 6>{kOriginEast_m - 20.0, 1.3e-310, 0.0, kOriginNorth_m + 40.0, 0.0,
                              -0.25},
        std::array<double, 6>{kOriginEast_m - 20.0, 0.25, 0.0, kOriginNorth_m + 40.0, 0.0,
                              -std::numeric_limits<double>::infinity()}}) {
    test::GeoTiff tiny = planeTiff();
    tiny.geotransform = geotransform;
    const std::string error = errorOf(writeTiff(tiny));
    EXPECT_NE(error.find("field.terrain: its geotransform is degenerate"), std::string::npos)
        << error;
  }
}

TEST_F(ElevationRaster, RefusesARasterThatMissesTheRun) {
  const std::filesystem::path file = writeTiff(planeTiff());
  // 1 km east: nowhere near.
  const std::string away = errorOf(file, {kOriginEast_m + 1000.0, kOriginNorth_m, kHeading_deg});
  EXPECT_NE(away.find("field.terrain: does not overlap the run"), std::string::npos) << away;
  EXPECT_NE(away.find("the raster covers easting 499980 to 500040"), std::string::npos) << away;
  // Heading south from the origin: the raster reaches only 10 m south.
  const std::string part = errorOf(file, {kOriginEast_m, kOriginNorth_m, 180.0});
  EXPECT_NE(part.find("covers only part of the run"), std::string::npos) << part;
}

}  // namespace
}  // namespace rowsim::field
