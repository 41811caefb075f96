#include "sim/field/field_tiles.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <memory>
#include <optional>
#include <tuple>

#include "sim/field/unevenness.hpp"

namespace rowsim::field {
namespace {

const std::filesystem::path kLeafletFile =
    std::filesystem::path(ROWSIM_MODELS_DIR) / "plants/soybean_leaflet.obj";

// A short soybean field with weeds on a meandering line, at the default
// roughness: 6 m x 1.6 m at 5 mm.
TerrainSpec shortTerrain() {
  TerrainSpec spec;
  spec.x_min_m = 0.0;
  spec.x_max_m = 6.0;
  spec.y_min_m = -0.8;
  spec.y_max_m = 0.8;
  spec.roughness_rms_m = 0.008;
  spec.roughness_correlation_m = 0.06;
  spec.line.meander_amplitude_m = 0.05;
  spec.line.meander_wavelength_m = 4.0;
  return spec;
}

PlantFieldSpec shortPlanting(const TerrainSpec& terrain) {
  PlantFieldSpec spec;
  spec.line = terrain.line;
  spec.x_begin_m = 0.3;
  spec.x_end_m = 5.7;
  spec.weeds_per_m2 = 4.0;
  spec.leaflet_mesh = kLeafletFile;
  return spec;
}

// The whole field, stitched from the tiles made in the given order.
struct Stitched {
  HeightGrid terrain;
  std::vector<Plant> plants;
};

Stitched stitch(const TiledField& field, bool backwards) {
  std::vector<FieldTile> tiles;
  for (std::int64_t i = 0; i < field.tileCount(); ++i) {
    tiles.push_back(field.makeTile(backwards ? field.tileCount() - 1 - i : i));
  }
  std::sort(tiles.begin(), tiles.end(),
            [](const FieldTile& a, const FieldTile& b) { return a.index < b.index; });
  Stitched out;
  out.terrain = tiles.front().terrain;
  out.terrain.nx = static_cast<int>(terrainColumns(field.terrainSpec()));
  out.terrain.z_m.assign(static_cast<std::size_t>(out.terrain.nx) * out.terrain.ny, 0.0f);
  for (const FieldTile& tile : tiles) {
    for (int iy = 0; iy < tile.terrain.ny; ++iy) {
      for (int ix = 0; ix < tile.terrain.nx; ++ix) {
        out.terrain.z_m[static_cast<std::size_t>(iy) * out.terrain.nx + tile.first_column + ix] =
            tile.terrain.z_m[static_cast<std::size_t>(iy) * tile.terrain.nx + ix];
      }
    }
    out.plants.insert(out.plants.end(), tile.plants.begin(), tile.plants.end());
  }
  // Tiles list their plants tile by tile; the whole field row by row.
  std::stable_sort(out.plants.begin(), out.plants.end(), [](const Plant& a, const Plant& b) {
    return std::make_tuple(a.weed, a.weed ? 0.0 : a.row_offset_m, a.base_W.x()) <
           std::make_tuple(b.weed, b.weed ? 0.0 : b.row_offset_m, b.base_W.x());
  });
  return out;
}

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void expectSamePlants(const std::vector<Plant>& a, const std::vector<Plant>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].weed, b[i].weed) << "plant " << i;
    ASSERT_TRUE(sameBits(a[i].row_offset_m, b[i].row_offset_m)) << "plant " << i;
    for (int k = 0; k < 3; ++k) ASSERT_TRUE(sameBits(a[i].base_W[k], b[i].base_W[k])) << i;
    ASSERT_EQ(a[i].mesh_W.vertices_m.size(), b[i].mesh_W.vertices_m.size()) << "plant " << i;
    ASSERT_EQ(std::memcmp(a[i].mesh_W.vertices_m.data(), b[i].mesh_W.vertices_m.data(),
                          a[i].mesh_W.vertices_m.size() * sizeof(Eigen::Vector3d)),
              0)
        << "plant " << i << "'s mesh";
    ASSERT_EQ(a[i].mesh_W.triangles, b[i].mesh_W.triangles) << "plant " << i;
  }
}

TEST(TiledField, AShortFieldIsByteIdenticalTiledAndWhole) {
  const TerrainSpec terrain = shortTerrain();
  const PlantFieldSpec planting = shortPlanting(terrain);
  // Whole: one tile longer than the field.
  const TiledField whole_field(terrain, 11, planting, 12, 100.0);
  ASSERT_EQ(whole_field.tileCount(), 1);
  const FieldTile whole = whole_field.makeTile(0);
  ASSERT_EQ(whole.terrain.nx, terrainColumns(terrain));
  // The single tile is generateTerrain and generatePlants themselves.
  EXPECT_EQ(whole.terrain.z_m, generateTerrain(terrain, 11).z_m);
  ASSERT_GT(whole.plants.size(), 100u);
  ASSERT_TRUE(
      std::any_of(whole.plants.begin(), whole.plants.end(), [](const Plant& p) { return p.weed; }));
  Stitched reference{whole.terrain, whole.plants};
  reference.plants = stitch(whole_field, false).plants;  // in the stitched order

  // Tiles of odd lengths, made forwards and backwards.
  for (const double tile_m : {0.37, 1.0, 2.5}) {
    const TiledField tiled(terrain, 11, planting, 12, tile_m);
    ASSERT_GT(tiled.tileCount(), 2) << tile_m;
    for (const bool backwards : {false, true}) {
      const Stitched got = stitch(tiled, backwards);
      EXPECT_EQ(std::memcmp(got.terrain.z_m.data(), whole.terrain.z_m.data(),
                            whole.terrain.z_m.size() * sizeof(float)),
                0)
          << "terrain in " << tile_m << " m tiles";
      expectSamePlants(got.plants, reference.plants);
    }
  }
}

// The unevenness is one surface over the field, drawn before any tile: a
// groove field on it is the same tiled and whole.
TEST(TiledField, AnUnevenGrooveFieldIsByteIdenticalTiledAndWhole) {
  TerrainSpec terrain = shortTerrain();
  terrain.groove = true;
  UnevennessSpec unevenness;
  unevenness.psd_m3 = unevennessPsd_m3(UnevennessClass::kD);
  unevenness.x_min_m = terrain.x_min_m;
  unevenness.x_max_m = terrain.x_max_m;
  unevenness.y_min_m = terrain.y_min_m;
  unevenness.y_max_m = terrain.y_max_m;
  terrain.measured = std::make_shared<const ElevationModel>(generateUnevenness(unevenness, 3));
  const std::optional<PlantFieldSpec> no_plants;  // a groove field: no plants
  const FieldTile whole = TiledField(terrain, 11, no_plants, 12, 100.0).makeTile(0);
  EXPECT_EQ(whole.terrain.z_m, generateTerrain(terrain, 11).z_m);
  for (const double tile_m : {0.37, 2.5}) {
    const Stitched got = stitch(TiledField(terrain, 11, no_plants, 12, tile_m), true);
    EXPECT_EQ(std::memcmp(got.terrain.z_m.data(), whole.terrain.z_m.data(),
                          whole.terrain.z_m.size() * sizeof(float)),
              0)
        << "terrain in " << tile_m << " m tiles";
  }
}

TEST(TiledField, NeighbouringTilesShareTheirEdgeColumn) {
  const TerrainSpec terrain = shortTerrain();
  const TiledField tiled(terrain, 3, std::nullopt, 4, 1.0);
  const FieldTile a = tiled.makeTile(1);
  const FieldTile b = tiled.makeTile(2);
  EXPECT_EQ(a.first_column + a.terrain.nx - 1, b.first_column);
  EXPECT_EQ(a.x_end_m, b.x_begin_m);
  for (int iy = 0; iy < a.terrain.ny; ++iy) {
    EXPECT_EQ(a.terrain.z_m[static_cast<std::size_t>(iy) * a.terrain.nx + a.terrain.nx - 1],
              b.terrain.z_m[static_cast<std::size_t>(iy) * b.terrain.nx]);
  }
  EXPECT_TRUE(a.plants.empty());
}

TEST(TiledField, FindsTheTileHoldingAPointAndClampsBeyondTheField) {
  const TiledField tiled(shortTerrain(), 3, std::nullopt, 4, 1.0);
  ASSERT_EQ(tiled.tileCount(), 6);
  EXPECT_EQ(tiled.tileIndexAt(-5.0), 0);
  EXPECT_EQ(tiled.tileIndexAt(0.5), 0);
  EXPECT_EQ(tiled.tileIndexAt(2.5), 2);
  EXPECT_EQ(tiled.tileIndexAt(5.999), 5);
  EXPECT_EQ(tiled.tileIndexAt(1e9), 5);
  for (std::int64_t i = 0; i < tiled.tileCount(); ++i) {
    const FieldTile tile = tiled.makeTile(i);
    EXPECT_EQ(tiled.tileIndexAt(0.5 * (tile.x_begin_m + tile.x_end_m)), i);
  }
}

TEST(PlantGenerator, TwoStretchesHoldExactlyThePlantsOfBoth) {
  const PlantFieldSpec planting = shortPlanting(shortTerrain());
  const PlantGenerator generator(planting, 9);
  const auto flat = [](double, double) { return 0.0; };
  std::vector<Plant> parts = generator.plantsIn(0.0, 2.35, flat);
  const std::vector<Plant> rest = generator.plantsIn(2.35, 6.0, flat);
  parts.insert(parts.end(), rest.begin(), rest.end());
  std::vector<Plant> whole = generator.plantsIn(0.0, 6.0, flat);
  const auto order = [](const Plant& a, const Plant& b) {
    return std::make_tuple(a.weed, a.row_offset_m, a.base_W.x()) <
           std::make_tuple(b.weed, b.row_offset_m, b.base_W.x());
  };
  std::sort(parts.begin(), parts.end(), order);
  std::sort(whole.begin(), whole.end(), order);
  expectSamePlants(parts, whole);
}

}  // namespace
}  // namespace rowsim::field
