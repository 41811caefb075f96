#pragma once
// What a renderer needs to draw a run's scenery, as the stage built it.

#include <Eigen/Geometry>
#include <deque>
#include <vector>

#include "sim/field/field_tiles.hpp"
#include "sim/field/height_grid.hpp"
#include "sim/field/target_line.hpp"
#include "sim/field/terrain.hpp"
#include "sim/geometry/triangle_mesh.hpp"

namespace rowsim::run {

// The field stage keeps the tiles from kSceneryBehind_m behind the rearmost
// of the tractor's rear axle and the laser sensor to ahead of the foremost
// [m, along world x]. Behind: the renderer's window reaches 3 m behind the
// sensor, moved in 1 m steps. Ahead: as far as the physics asks of the
// ground (the front tyres' patches, the laser's fan) and kSceneryMargin_m
// more, or, while a renderer draws the run, kViewAhead_m: its window, 7 m
// ahead of the sensor plus its 1 m step. The results are the same either
// way: no tyre and no ray reaches a tile beyond the physics' reach.
inline constexpr double kSceneryBehind_m = 5.0;
inline constexpr double kViewAhead_m = 10.0;
// Beyond the farthest tyre patch or laser ray ahead [m]: the tractor's yaw
// (a front wheel 0.6 m off its centre line moves 0.1 m ahead at 10 deg),
// its pitch and a step's travel (0.05 m at 10 m/s) move either by less.
inline constexpr double kSceneryMargin_m = 1.0;

// Who looks at a field's scenery: only the physics, or a renderer too.
enum class SceneryViewer { kPhysics, kRenderer };

struct FieldScene {
  field::TargetLine line;      // the target line
  field::TerrainSpec terrain;  // the whole field's terrain: its extent, grid and roughness
  // The tiles made and not yet dropped, in order along x (consecutive
  // indices): terrain heights [m, world] and soybean plants and weeds.
  std::deque<field::FieldTile> tiles;

  // Height at (x, y) [m, world] on the live tile holding x; beyond the live
  // tiles, on the nearest one's edge. 0 with no tile.
  double heightAt(double x_m, double y_m) const;

  // The live terrain from the grid column at or below x_begin_m to the one
  // at or above x_end_m, clipped to the live tiles, as one grid (its x0_m
  // the first column's x) [m, world]. An empty grid with no tile.
  field::HeightGrid terrainBetween(double x_begin_m, double x_end_m) const;

  // A bound below every height the surface can take [m, world z]: the
  // groove's bottom (if any) below the lowest measured height (or 0)
  // less six roughness RMS.
  double lowestSurface_m() const;
};

struct RigScene {
  struct Prop {
    geometry::TriangleMesh mesh_M;  // in the prop's frame M [m]
    Eigen::Isometry3d X_WM;         // the prop's pose in the world, as the stage last set it [m]
    bool plate = false;             // the sliding plate (drawn lighter)
  };
  std::vector<Prop> props;
};

}  // namespace rowsim::run
