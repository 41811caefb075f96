// A field on a measured elevation model (field.terrain): a GeoTIFF made
// here, as a drone survey's would be, of a field sloping 3 % across the row
// and 1.5 % along it with a 0.2 m hump, in UTM coordinates at a heading of
// 72 degrees. The terrain the tyres and the laser meet is that surface with
// the groove cut into it, and in closed loop the implement follows the
// groove over it.

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "sim/core/input_error.hpp"
#include "sim/core/units.hpp"
#include "sim/run/field_scene.hpp"
#include "sim/run/records.hpp"
#include "sim/run/simulation.hpp"
#include "tests/field/geotiff_writer.hpp"
#include "tests/run/short_run.hpp"
#include "tests/support/temp_folder_test.hpp"

namespace rowsim::run {
namespace {

constexpr double kOriginEast_m = 612345.6;
constexpr double kOriginNorth_m = 4812345.6;
constexpr double kHeading_deg = 72.0;

// The surveyed surface in the world frame, relative to the origin [m].
double surface_m(double x_m, double y_m) {
  const double hump_m = 0.2 * std::exp(-(std::pow(x_m - 12.0, 2) + y_m * y_m) / (2.0 * 1.5 * 1.5));
  return 0.015 * x_m + 0.03 * y_m + hump_m;
}

// World (x, y) from (easting, northing) at the test's placement [m].
std::array<double, 2> worldOf(double east_m, double north_m) {
  const double s = std::sin(kHeading_deg * kRadPerDeg);
  const double c = std::cos(kHeading_deg * kRadPerDeg);
  const double de = east_m - kOriginEast_m;
  const double dn = north_m - kOriginNorth_m;
  return {de * s + dn * c, -de * c + dn * s};
}

double rms(const std::vector<double>& values) {
  double sum = 0;
  for (const double v : values) sum += v * v;
  return std::sqrt(sum / static_cast<double>(values.size()));
}

class MeasuredTerrain : public test::TempFolderTest {
 protected:
  void SetUp() override {
    test::TempFolderTest::SetUp();
    test::GeoTiff tiff;
    // 0.1 m pixels over 40 m x 40 m around the row, north-up.
    tiff.width = 400;
    tiff.height = 400;
    tiff.geotransform = {kOriginEast_m - 10.0, 0.1, 0.0, kOriginNorth_m + 30.0, 0.0, -0.1};
    tiff.height_m = [](double east_m, double north_m) {
      const auto [x_m, y_m] = worldOf(east_m, north_m);
      return 180.0 + surface_m(x_m, y_m);
    };
    dem_ = dir_ / "survey.tif";
    test::writeGeoTiff(dem_, tiff);
  }

  // The groove at 1 m/s on the survey, then `more` overrides: a clean V
  // (no ragged groove), so that its depth and the lean's bias are the hand
  // figures below.
  scenario::Scenario groove(const std::vector<std::string>& more) const {
    std::vector<std::string> overrides = {
        "field.groove_shift_mm=0",
        "field.groove_crumble_mm=0",
        "field.groove_fill_mm=0",
        "field.terrain=" + dem_.string(),
        "field.terrain_origin_x_m=" + std::to_string(kOriginEast_m),
        "field.terrain_origin_y_m=" + std::to_string(kOriginNorth_m),
        "field.terrain_heading_deg=" + std::to_string(kHeading_deg),
        "tractor.run_length_m=12",
        "field.length_m=22"};
    overrides.insert(overrides.end(), more.begin(), more.end());
    return test::shippedScenario("scenarios/field/line_marker_1.0.yaml", overrides);
  }

  std::filesystem::path dem_;
};

TEST_F(MeasuredTerrain, TheFieldIsTheSurveyedSurfaceWithTheGrooveCutIntoIt) {
  Simulation sim(groove({"field.roughness_rms_mm=0"}));
  const FieldScene* scene = sim.stage().fieldScene();
  ASSERT_NE(scene, nullptr);
  // Off the groove (60 mm wide on y = 0): the survey, through two bilinear
  // interpolations (0.1 m pixels, then the 5 mm grid) of a surface whose
  // curvature (the hump's, 0.09 /m) bends it by at most 0.1 mm between
  // pixels, and Float32 heights.
  constexpr double kInterpolation_m = 3e-4;
  for (const double x_m : {1.0, 2.5, 4.0, 5.5}) {
    for (const double y_m : {-0.9, -0.3, 0.2, 0.8}) {
      EXPECT_NEAR(scene->heightAt(x_m, y_m), surface_m(x_m, y_m), kInterpolation_m)
          << "x " << x_m << " y " << y_m;
    }
  }
  // The groove's bottom lies its depth below the surveyed surface.
  const double depth_m = 0.070;
  EXPECT_NEAR(scene->heightAt(3.0, scene->line.y_m(3.0)), surface_m(3.0, 0.0) - depth_m, 2e-3);
}

TEST_F(MeasuredTerrain, TheImplementFollowsTheGrooveOverTheSurveyedSlopes) {
  Simulation sim(groove({}));
  test::runToEnd(sim);
  std::vector<double> tractor_m, implement_m;
  for (const StationRow& row : *sim.stage().stations()) {
    tractor_m.push_back(row.tractor_offset_m);
    implement_m.push_back(row.implement_offset_m);
  }
  ASSERT_FALSE(tractor_m.empty());
  // On the cross-slope the machine leans downhill (to the right, -y) by
  // at least the slope, 0.03 rad, and more as the downhill tyres take more
  // load. The laser beam, plumb in the sensor's frame, then meets the
  // groove's bottom, 470 mm below the mirror (sensor.mount_height_mm 400
  // and the groove's 70), that much uphill of the sensor, and the
  // controller, centring the groove under its beam, holds the sensor
  // downhill of it by about 0.47 m x 0.03 = 14 mm.
  double mean_m = 0;
  for (const double v : implement_m) mean_m += v;
  mean_m /= static_cast<double>(implement_m.size());
  std::vector<double> about_mean_m;
  for (const double v : implement_m) about_mean_m.push_back(v - mean_m);
  const double lean_bias_m = 0.47 * 0.03;
  EXPECT_LT(mean_m, -0.8 * lean_bias_m);
  EXPECT_GT(mean_m, -2.0 * lean_bias_m);
  // The driver weaves about 50 mm RMS; on the flat the implement stays
  // within 5-10 mm RMS of the groove here. Over the slopes and the hump it
  // must still hold the groove far better than the tractor does.
  EXPECT_GT(rms(tractor_m), 0.03);
  EXPECT_LT(rms(about_mean_m), 0.3 * rms(tractor_m));
  RecordProperty("tractor_rms_mm", std::to_string(1e3 * rms(tractor_m)));
  RecordProperty("implement_mean_mm", std::to_string(1e3 * mean_m));
  RecordProperty("implement_sd_mm", std::to_string(1e3 * rms(about_mean_m)));
}

TEST_F(MeasuredTerrain, ARasterThatMissesTheRunIsAnInputError) {
  try {
    groove({"field.terrain_heading_deg=252"});  // the row turned round: off the raster
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("field.terrain: covers only part of the run"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace rowsim::run
