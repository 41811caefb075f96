// The field run keeps only the scenery near the machine (sim/run/
// field_scene.hpp): tiles from kSceneryBehind_m behind it to as far ahead
// as the tyres and the laser reach, kSceneryMargin_m more (or a renderer's
// kViewAhead_m), made as it advances and dropped behind it, each the same
// as the tile made on its own; and what the run computes is the same
// whichever stretch it keeps. A 40 m soybean run at 3 m/s.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>

#include "sim/run/field_scene.hpp"
#include "sim/run/simulation.hpp"
#include "sim/world/tractor.hpp"
#include "tests/run/same_run.hpp"
#include "tests/run/short_run.hpp"

namespace rowsim::run {
namespace {

// The tractor's front tyres reach about 2.1 m ahead of its rear axle, the
// implement's sensor stands about 1.5 m behind it: the kept stretch (5 m
// behind the sensor to 3.1 m ahead of the axle), in 2 m tiles rounded out
// at both ends, is at most this many tiles.
constexpr std::size_t kMostLiveTiles = 7;
// With a renderer's 10 m ahead of the rear axle.
constexpr std::size_t kMostLiveTilesViewed = 10;

scenario::Scenario longFastRun() {
  return test::shippedScenario(
      "scenarios/field/soybean_1.5.yaml",
      {"tractor.run_length_m=40", "field.length_m=50", "tractor.speed_m_s=3"});
}

// Steps the run to its end, checking at every step that its tiles are
// consecutive, reach kSceneryBehind_m behind the rearmost of the rear
// axle and the sensor, and stand beyond every tyre's patch and every
// laser ray ahead (and, `ahead_m` > 0, that far ahead of the rear axle).
// Returns the most tiles it kept.
std::size_t checkTilesAlongTheRun(Simulation& sim, double field_length_m, double ahead_m) {
  const FieldScene* scene = sim.stage().fieldScene();
  EXPECT_NE(scene, nullptr);
  if (scene == nullptr) return 0;
  const world::Tractor& tractor = *sim.stage().tractor();
  std::size_t most_tiles = 0;
  while (!sim.finished()) {
    sim.step();
    most_tiles = std::max(most_tiles, scene->tiles.size());
    const double x_axle_m = tractor.X_WC().translation().x();
    const double x_sensor_m = sim.implement().X_WS().translation().x();
    const double x_rear_m = std::min(x_axle_m, x_sensor_m);
    EXPECT_LE(scene->tiles.front().x_begin_m, std::max(0.0, x_rear_m - kSceneryBehind_m))
        << x_axle_m;
    // The farthest ground ahead the physics asks for: each tyre's front
    // edge, and the sensor's rays (the fan reaches under 1 m).
    double x_reach_m = x_sensor_m + 1.0;
    for (int i = 0; i < 4; ++i) {
      x_reach_m = std::max(x_reach_m, tractor.X_W_wheel(i).translation().x() +
                                          tractor.geometry().wheels[i].radius_m);
    }
    const double x_end_m = scene->tiles.back().x_end_m;
    EXPECT_GE(x_end_m, std::min(field_length_m, x_reach_m + 0.5 * kSceneryMargin_m)) << x_axle_m;
    if (ahead_m > 0) {
      EXPECT_GE(x_end_m, std::min(field_length_m, x_axle_m + ahead_m)) << x_axle_m;
    }
    for (std::size_t i = 1; i < scene->tiles.size(); ++i) {
      EXPECT_EQ(scene->tiles[i].index, scene->tiles[i - 1].index + 1);
    }
    if (::testing::Test::HasFailure()) break;
  }
  return most_tiles;
}

TEST(FieldTiles, TheRunKeepsOnlyTheTilesNearTheMachine) {
  const scenario::Scenario s = longFastRun();
  Simulation sim(s);
  EXPECT_LE(checkTilesAlongTheRun(sim, s.field.length_m, 0), kMostLiveTiles);
  const FieldScene& scene = *sim.stage().fieldScene();
  // The machine ended about 43 m down the field: the start is long dropped.
  EXPECT_GT(scene.tiles.front().index, 15);

  // A live tile is the tile made on its own, byte for byte.
  const field::FieldTile& live = scene.tiles.back();
  const field::HeightGrid window = scene.terrainBetween(live.x_begin_m, live.x_end_m);
  ASSERT_EQ(window.nx, live.terrain.nx);
  EXPECT_EQ(std::memcmp(window.z_m.data(), live.terrain.z_m.data(),
                        live.terrain.z_m.size() * sizeof(float)),
            0);
  EXPECT_EQ(
      scene.heightAt(live.x_begin_m, 0.0),
      field::terrainHeightAt(scene.terrain, live.terrain, live.first_column, live.x_begin_m, 0.0));
}

TEST(FieldTiles, ARenderedRunKeepsTheRenderersViewAhead) {
  const scenario::Scenario s = longFastRun();
  Simulation sim(s, 1, {}, SceneryViewer::kRenderer);
  EXPECT_LE(checkTilesAlongTheRun(sim, s.field.length_m, kViewAhead_m), kMostLiveTilesViewed);
}

TEST(FieldTiles, WhatARunComputesDoesNotDependOnTheStretchItKeeps) {
  // The fan wanders over the neighbouring rows (a short stroke, a wild
  // weave), so their plant meshes join the world; the renderer's 10 m
  // ahead and the physics' 3 m give the same run, bit for bit.
  const scenario::Scenario s = test::shippedScenario(
      "scenarios/field/soybean_1.5.yaml",
      {"tractor.run_length_m=8", "field.length_m=16", "implement.stroke_mm=10",
       "driver.weave_rms_mm=500", "driver.weave_correlation_m=3"});
  const test::Outputs kept_short = test::runWith(s, 2, 0, SceneryViewer::kPhysics);
  EXPECT_GT(kept_short.faces.size(), 100u);
  test::expectSame(kept_short, test::runWith(s, 2, 0, SceneryViewer::kRenderer));
}

}  // namespace
}  // namespace rowsim::run
