// The field run keeps only the scenery near the machine (sim/run/
// field_scene.hpp): tiles from kSceneryBehind_m behind it to
// kSceneryAhead_m ahead, made as it advances and dropped behind it, each
// the same as the tile made on its own. A 40 m soybean run at 3 m/s.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>

#include "sim/run/field_scene.hpp"
#include "sim/run/simulation.hpp"
#include "sim/world/tractor.hpp"
#include "tests/run/short_run.hpp"

namespace rowsim::run {
namespace {

// The tractor spans about 3 m from its rear axle forward, the implement
// about 1.5 m behind it: the kept stretch, in 2 m tiles rounded out at both
// ends, is at most this many tiles.
constexpr std::size_t kMostLiveTiles = 12;

TEST(FieldTiles, TheRunKeepsOnlyTheTilesNearTheMachine) {
  const scenario::Scenario s = test::shippedScenario(
      "scenarios/field/soybean_1.5.yaml",
      {"tractor.run_length_m=40", "field.length_m=50", "tractor.speed_m_s=3"});
  Simulation sim(s);
  const FieldScene* scene = sim.stage().fieldScene();
  ASSERT_NE(scene, nullptr);
  std::size_t most_tiles = 0;
  std::int64_t first_index_seen_last = 0;
  while (!sim.finished()) {
    sim.step();
    most_tiles = std::max(most_tiles, scene->tiles.size());
    // Consecutive tiles, covering the machine and the margins.
    const double x_m = sim.stage().tractor()->X_WC().translation().x();
    ASSERT_LE(scene->tiles.front().x_begin_m, std::max(0.0, x_m - kSceneryBehind_m)) << x_m;
    ASSERT_GE(scene->tiles.back().x_end_m, std::min(s.field.length_m, x_m + kSceneryAhead_m))
        << x_m;
    for (std::size_t i = 1; i < scene->tiles.size(); ++i) {
      ASSERT_EQ(scene->tiles[i].index, scene->tiles[i - 1].index + 1);
    }
    first_index_seen_last = scene->tiles.front().index;
  }
  EXPECT_LE(most_tiles, kMostLiveTiles);
  // The machine ended about 43 m down the field: the start is long dropped.
  EXPECT_GT(first_index_seen_last, 15);

  // A live tile is the tile made on its own, byte for byte.
  const field::FieldTile& live = scene->tiles.back();
  const field::HeightGrid window = scene->terrainBetween(live.x_begin_m, live.x_end_m);
  ASSERT_EQ(window.nx, live.terrain.nx);
  EXPECT_EQ(std::memcmp(window.z_m.data(), live.terrain.z_m.data(),
                        live.terrain.z_m.size() * sizeof(float)),
            0);
  EXPECT_EQ(
      scene->heightAt(live.x_begin_m, 0.0),
      field::terrainHeightAt(scene->terrain, live.terrain, live.first_column, live.x_begin_m, 0.0));
}

}  // namespace
}  // namespace rowsim::run
