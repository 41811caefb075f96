#include "sim/field/field_tiles.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "sim/field/spec_checks.hpp"

namespace rowsim::field {

TiledField::TiledField(const TerrainSpec& terrain, std::uint64_t terrain_seed,
                       const std::optional<PlantFieldSpec>& plants, std::uint64_t plant_seed,
                       double tile_length_m)
    : terrain_(terrain), terrain_seed_(terrain_seed) {
  requirePositive("TiledField tile_length_m", tile_length_m);
  checkTerrainSpec(terrain_);
  if (plants) plants_.emplace(*plants, plant_seed);
  columns_ = terrainColumns(terrain_);
  tile_columns_ = std::max<std::int64_t>(
      1, static_cast<std::int64_t>(std::llround(tile_length_m / terrain_.spacing_m)));
  // Tiles share their edge column: columns_ - 1 cells in tiles of C cells.
  tile_count_ = std::max<std::int64_t>(1, (columns_ - 1 + tile_columns_ - 1) / tile_columns_);
}

std::int64_t TiledField::tileIndexAt(double x_m) const {
  const double cells = (x_m - terrain_.x_min_m) / terrain_.spacing_m;
  if (!(cells > 0.0)) return 0;
  const double tile = std::min(std::floor(cells / static_cast<double>(tile_columns_)),
                               static_cast<double>(tile_count_ - 1));
  return static_cast<std::int64_t>(tile);
}

FieldTile TiledField::makeTile(std::int64_t index) const {
  FieldTile tile;
  tile.index = index;
  tile.first_column = index * tile_columns_;
  const std::int64_t last_column = std::min(columns_ - 1, tile.first_column + tile_columns_);
  const auto columnX_m = [this](std::int64_t column) {
    return terrain_.x_min_m + static_cast<double>(column) * terrain_.spacing_m;
  };
  tile.x_begin_m = columnX_m(tile.first_column);
  tile.x_end_m = columnX_m(last_column);
  tile.terrain = generateTerrainColumns(terrain_, terrain_seed_, tile.first_column,
                                        static_cast<int>(last_column - tile.first_column + 1));
  if (!plants_) return tile;

  // A plant's foot may lie beyond its tile's columns (scatter along the
  // row, the offset across a meandering line): its height then comes from
  // the four samples around it, made on their own by the same generator,
  // so the foot stands as high as on the tile that holds those samples.
  const auto ground_z_m = [&](double x_m, double y_m) {
    const SamplePosition x = locateSample(x_m, terrain_.x_min_m, terrain_.spacing_m, columns_);
    if (x.index >= tile.first_column && std::min(x.index + 1, columns_ - 1) <= last_column) {
      return terrainHeightAt(terrain_, tile.terrain, tile.first_column, x_m, y_m);
    }
    return terrainHeightNear(terrain_, terrain_seed_, x_m, y_m);
  };
  // The first and the last tile also take any plant beyond the grid's ends.
  constexpr double kUnbounded_m = std::numeric_limits<double>::infinity();
  tile.plants =
      plants_->plantsIn(index == 0 ? -kUnbounded_m : tile.x_begin_m,
                        index == tile_count_ - 1 ? kUnbounded_m : tile.x_end_m, ground_z_m);
  return tile;
}

}  // namespace rowsim::field
