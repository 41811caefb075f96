#include "sim/run/field_scene.hpp"

#include <algorithm>
#include <cmath>

namespace rowsim::run {

double FieldScene::heightAt(double x_m, double y_m) const {
  if (tiles.empty()) return 0.0;
  const auto holding = std::find_if(tiles.begin(), tiles.end(),
                                    [x_m](const field::FieldTile& t) { return x_m < t.x_end_m; });
  const field::FieldTile& tile = holding == tiles.end() ? tiles.back() : *holding;
  const double x_on_tile_m = std::clamp(x_m, tile.x_begin_m, tile.x_end_m);
  return field::terrainHeightAt(terrain, tile.terrain, tile.first_column, x_on_tile_m, y_m);
}

field::HeightGrid FieldScene::terrainBetween(double x_begin_m, double x_end_m) const {
  field::HeightGrid grid;
  if (tiles.empty()) return grid;
  const std::int64_t live_first = tiles.front().first_column;
  const std::int64_t live_last = tiles.back().first_column + tiles.back().terrain.nx - 1;
  const auto column = [this](double x_m, bool up) {
    const double cells = (x_m - terrain.x_min_m) / terrain.spacing_m;
    return static_cast<std::int64_t>(up ? std::ceil(cells) : std::floor(cells));
  };
  const std::int64_t first = std::clamp(column(x_begin_m, false), live_first, live_last);
  const std::int64_t last = std::clamp(column(x_end_m, true), first, live_last);
  grid.spacing_m = terrain.spacing_m;
  grid.x0_m = terrain.x_min_m + static_cast<double>(first) * terrain.spacing_m;
  grid.y0_m = tiles.front().terrain.y0_m;
  grid.nx = static_cast<int>(last - first + 1);
  grid.ny = tiles.front().terrain.ny;
  grid.z_m.resize(static_cast<std::size_t>(grid.nx) * grid.ny);
  for (const field::FieldTile& tile : tiles) {
    // The tile's columns inside the window (a shared edge column is copied
    // twice, with the same value).
    const std::int64_t from = std::max(first, tile.first_column);
    const std::int64_t to = std::min(last, tile.first_column + tile.terrain.nx - 1);
    if (from > to) continue;
    for (int iy = 0; iy < grid.ny; ++iy) {
      const float* source = tile.terrain.z_m.data() +
                            static_cast<std::size_t>(iy) * tile.terrain.nx +
                            static_cast<std::size_t>(from - tile.first_column);
      std::copy(source, source + (to - from + 1),
                grid.z_m.data() + static_cast<std::size_t>(iy) * grid.nx +
                    static_cast<std::size_t>(from - first));
    }
  }
  return grid;
}

double FieldScene::lowestSurface_m() const {
  const double base_m = terrain.measured ? std::min(0.0, terrain.measured->lowest_m()) : 0.0;
  return base_m - (terrain.groove ? terrain.groove_depth_m : 0.0) - 6.0 * terrain.roughness_rms_m;
}

}  // namespace rowsim::run
