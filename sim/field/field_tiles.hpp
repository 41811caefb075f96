#pragma once
// A field of any length, generated tile by tile along the row: terrain and
// plants for the stretch the machine is on, made when it comes near and
// dropped once it has passed, so memory stays flat in the field's length.

#include <cstdint>
#include <optional>
#include <vector>

#include "sim/field/height_grid.hpp"
#include "sim/field/plant_field.hpp"
#include "sim/field/terrain.hpp"

namespace rowsim::field {

// One stretch of the field. Tile k holds grid columns k * C .. (k + 1) * C
// (C columns per tile; the last tile ends with the grid), so it shares its
// last column with the next tile's first and the surfaces meet exactly.
struct FieldTile {
  std::int64_t index = 0;         // tile number from the field's start [-]
  std::int64_t first_column = 0;  // the terrain's first column in the whole grid [-]
  double x_begin_m = 0.0;         // x of the first column [m, world]
  double x_end_m = 0.0;           // x of the first column of the next tile [m, world]
  HeightGrid terrain;             // the tile's columns, all rows [m, world]
  // Crop plants whose slot, and weeds whose abscissa, lie in [x_begin_m,
  // x_end_m) (the first tile from -inf, the last to +inf), in
  // PlantGenerator order.
  std::vector<Plant> plants;
};

class TiledField {
 public:
  // `terrain` spans the whole field; `plants` (none for a groove field)
  // plants it. Tiles are tile_length_m long, rounded to whole grid columns
  // (at least one). Every tile is a function of the specs, the seeds and
  // its index alone: the same field, bit for bit, whatever the tile length
  // and whichever tiles are made when. Throws as generateTerrainColumns and
  // PlantGenerator do for a bad spec.
  TiledField(const TerrainSpec& terrain, std::uint64_t terrain_seed,
             const std::optional<PlantFieldSpec>& plants, std::uint64_t plant_seed,
             double tile_length_m);

  std::int64_t tileCount() const { return tile_count_; }
  // The tile whose stretch holds x_m, clamped to the field's tiles.
  std::int64_t tileIndexAt(double x_m) const;
  // Generates tile `index` (0 <= index < tileCount()).
  FieldTile makeTile(std::int64_t index) const;

  const TerrainSpec& terrainSpec() const { return terrain_; }

 private:
  TerrainSpec terrain_;
  std::uint64_t terrain_seed_;
  std::optional<PlantGenerator> plants_;
  std::int64_t columns_ = 0;       // the whole grid's columns
  std::int64_t tile_columns_ = 1;  // C
  std::int64_t tile_count_ = 0;
};

}  // namespace rowsim::field
