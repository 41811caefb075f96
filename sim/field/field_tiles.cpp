#include "sim/field/field_tiles.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "sim/field/spec_checks.hpp"

namespace rowsim::field {
namespace {

// A plant's foot may lie beyond its tile's columns (scatter along the row,
// the offset across a meandering line): the tile's terrain is made this
// much wider for the feet, and a foot beyond even that gets the four
// samples around it made on their own. Both come from the same generator,
// so the foot's height is the same either way.
constexpr double kFootMargin_m = 0.25;

}  // namespace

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
  if (!plants_) {
    tile.terrain = generateTerrainColumns(terrain_, terrain_seed_, tile.first_column,
                                          static_cast<int>(last_column - tile.first_column + 1));
    return tile;
  }

  // The terrain with a margin for the plants' feet, then cut to the tile.
  const auto margin = static_cast<std::int64_t>(std::ceil(kFootMargin_m / terrain_.spacing_m));
  const std::int64_t wide_first = std::max<std::int64_t>(0, tile.first_column - margin);
  const std::int64_t wide_last = std::min(columns_ - 1, last_column + margin);
  const HeightGrid wide = generateTerrainColumns(terrain_, terrain_seed_, wide_first,
                                                 static_cast<int>(wide_last - wide_first + 1));
  const auto ground_z_m = [&](double x_m, double y_m) {
    const double cells = std::clamp((x_m - terrain_.x_min_m) / terrain_.spacing_m, 0.0,
                                    static_cast<double>(columns_ - 1));
    // The column terrainHeightAt starts from, and the one after it.
    const std::int64_t column =
        std::min(static_cast<std::int64_t>(cells), std::max<std::int64_t>(columns_ - 2, 0));
    const std::int64_t next = std::min(column + 1, columns_ - 1);
    if (column >= wide_first && next <= wide_last) {
      return terrainHeightAt(terrain_, wide, wide_first, x_m, y_m);
    }
    const HeightGrid around = generateTerrainColumns(terrain_, terrain_seed_, column,
                                                     static_cast<int>(next - column + 1));
    return terrainHeightAt(terrain_, around, column, x_m, y_m);
  };
  // The first and the last tile also take any plant beyond the grid's ends.
  constexpr double kUnbounded_m = std::numeric_limits<double>::infinity();
  tile.plants =
      plants_->plantsIn(index == 0 ? -kUnbounded_m : tile.x_begin_m,
                        index == tile_count_ - 1 ? kUnbounded_m : tile.x_end_m, ground_z_m);

  tile.terrain.x0_m = tile.x_begin_m;
  tile.terrain.y0_m = wide.y0_m;
  tile.terrain.spacing_m = wide.spacing_m;
  tile.terrain.nx = static_cast<int>(last_column - tile.first_column + 1);
  tile.terrain.ny = wide.ny;
  const std::size_t skip = static_cast<std::size_t>(tile.first_column - wide_first);
  tile.terrain.z_m.reserve(static_cast<std::size_t>(tile.terrain.nx) * tile.terrain.ny);
  for (int iy = 0; iy < tile.terrain.ny; ++iy) {
    const float* row = wide.z_m.data() + static_cast<std::size_t>(iy) * wide.nx + skip;
    tile.terrain.z_m.insert(tile.terrain.z_m.end(), row, row + tile.terrain.nx);
  }
  return tile;
}

}  // namespace rowsim::field
