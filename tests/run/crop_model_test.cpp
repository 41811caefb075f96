// The indoor crop model (rig.target crop_model, chapter 4): a replica
// soybean plant made by the field's plant model, at field.plant_stage,
// stands on the rig's table, turned with its leaves across the laser's
// line, and the controller reads it as a row. Standing still 40 mm left of
// the sensor, it is found on nearly every face and read on its canopy. A
// replica is made as the nominal plant of its stage
// (rig.crop_model_leaf_scatter 0), symmetric about its stem across the
// scan, and read there within the thesis's 5.7 mm; a seedling's leaves
// (scatter 1) put its canopy's centre off its stem
// (docs/validation.md, "The indoor crop model").

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "sim/core/input_error.hpp"
#include "sim/run/field_scene.hpp"
#include "sim/run/metrics.hpp"
#include "sim/run/simulation.hpp"
#include "tests/run/short_run.hpp"

namespace rowsim::run {
namespace {

// The replica's reach across the scan line (world y) to the left and to
// the right of its stem [m]: the table's props above its top.
struct Reach {
  double left_m = 0, right_m = 0, along_m = 0;
};
Reach replicaReach(const Simulation& sim) {
  const RigScene* scene = sim.stage().rigScene();
  EXPECT_NE(scene, nullptr);
  Reach reach;
  if (scene == nullptr) return reach;
  for (const Eigen::Vector3d& v : scene->props.back().mesh_M.vertices_m) {
    if (v.z() <= 1e-6) continue;  // the table's top
    reach.left_m = std::max(reach.left_m, v.y());
    reach.right_m = std::max(reach.right_m, -v.y());
    reach.along_m = std::max(reach.along_m, std::abs(v.x()));
  }
  return reach;
}

TEST(CropModel, AReplicaPlantIsFoundAndReadOnItsStem) {
  Simulation sim(test::shippedScenario("scenarios/indoor/static_detection.yaml",
                                       {"rig.target=crop_model", "sensor.mount_height_mm=400"}));
  EXPECT_NE(sim.controllerConfig().find("mode=row"), std::string::npos);
  // The replica's canopy spans more across the row (y) than along it (x),
  // as far to either side of its stem: its unifoliates' 100 mm tip to tip,
  // the trifoliate along the row between them. 0.1 mm: the leaflet mesh
  // is mirror-symmetric about its midrib to its vertices' rounding.
  const Reach reach = replicaReach(sim);
  EXPECT_GT(reach.left_m + reach.right_m, 2.0 * reach.along_m);
  EXPECT_NEAR(reach.left_m + reach.right_m, 0.100, 0.002);
  EXPECT_NEAR(reach.left_m, reach.right_m, 1e-4);

  test::runToEnd(sim);
  const nlohmann::json m = computeMetrics(sim);
  EXPECT_GT(m["detection_found_fraction"].get<double>(), 0.9);
  EXPECT_LT(m["detection_rms_mm"].get<double>(), 5.7);  // the thesis's bound (chapter 4)
}

TEST(CropModel, ASeedlingsLeavesPutItsCanopyOffItsStem) {
  // Leaves of a field seedling's scatter (10 % in size, 8-20 deg in angle
  // each): over five seeds, some replica reaches further to one side than
  // the other by more than a leaf's 10 % of its 50 mm half-span.
  double largest_lean_m = 0.0;
  for (int seed = 1; seed <= 5; ++seed) {
    const Simulation sim(test::shippedScenario(
        "scenarios/indoor/static_detection.yaml",
        {"rig.target=crop_model", "sensor.mount_height_mm=400", "rig.crop_model_leaf_scatter=1",
         "sim.seed=" + std::to_string(seed)}));
    const Reach reach = replicaReach(sim);
    largest_lean_m = std::max(largest_lean_m, std::abs(reach.left_m - reach.right_m));
  }
  EXPECT_GT(largest_lean_m, 0.005);
}

// Triangles of the table's props above the table top: the replica.
std::size_t replicaTriangles(const std::string& stage) {
  Simulation sim(test::shippedScenario(
      "scenarios/indoor/static_detection.yaml",
      {"rig.target=crop_model", "sensor.mount_height_mm=400", "field.plant_stage=" + stage}));
  const RigScene* scene = sim.stage().rigScene();
  EXPECT_NE(scene, nullptr);
  return scene == nullptr ? 0 : scene->props.back().mesh_M.triangles.size();
}

TEST(CropModel, TheReplicaIsAPlantOfTheFieldsStage) {
  // VE: cotyledons and folded unifoliates (4 blades); V3: unifoliates and
  // four trifoliates (14 blades).
  EXPECT_GT(replicaTriangles("V3"), replicaTriangles("VE") + 9 * 28);
}

TEST(CropModel, TheSlidingPlateStepIsForTheVModelOnly) {
  EXPECT_THROW(test::shippedScenario("scenarios/indoor/step_60mm.yaml", {"rig.target=crop_model"}),
               InputError);
}

}  // namespace
}  // namespace rowsim::run
