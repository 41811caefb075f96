// The indoor crop model (rig.target crop_model, chapter 4): a replica
// soybean plant made by the field's plant model stands on the rig's table,
// turned with its leaves across the laser's line, and the controller reads
// it as a row. Standing still 40 mm left of the sensor, it is found on
// every face and detected to within the thesis's 5.7 mm at 400 mm.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "sim/core/input_error.hpp"
#include "sim/run/field_scene.hpp"
#include "sim/run/metrics.hpp"
#include "sim/run/simulation.hpp"
#include "tests/run/short_run.hpp"

namespace rowsim::run {
namespace {

TEST(CropModel, AReplicaPlantIsFoundAndDetectedAsTheThesisDid) {
  Simulation sim(test::shippedScenario("scenarios/indoor/static_detection.yaml",
                                       {"rig.target=crop_model", "sensor.mount_height_mm=400"}));
  EXPECT_NE(sim.controllerConfig().find("mode=row"), std::string::npos);
  // The replica's canopy spans more across the row (y) than along it (x).
  const RigScene* scene = sim.stage().rigScene();
  ASSERT_NE(scene, nullptr);
  const geometry::TriangleMesh& table = scene->props.back().mesh_M;
  double x_span = 0, y_span = 0;
  for (const Eigen::Vector3d& v : table.vertices_m) {
    if (v.z() <= 1e-6) continue;  // the table's top
    x_span = std::max(x_span, std::abs(v.x()));
    y_span = std::max(y_span, std::abs(v.y()));
  }
  EXPECT_GT(y_span, x_span);
  EXPECT_GT(y_span, 0.02);  // leaves, not a bare stem

  test::runToEnd(sim);
  const nlohmann::json m = computeMetrics(sim);
  EXPECT_GT(m["detection_found_fraction"].get<double>(), 0.9);
  EXPECT_LT(m["detection_rms_mm"].get<double>(), 5.7);  // chapter 4's bound
}

TEST(CropModel, TheSlidingPlateStepIsForTheVModelOnly) {
  EXPECT_THROW(test::shippedScenario("scenarios/indoor/step_60mm.yaml", {"rig.target=crop_model"}),
               InputError);
}

}  // namespace
}  // namespace rowsim::run
