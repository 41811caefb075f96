#pragma once
// The scenery a field run keeps around the machine: tiles of terrain and
// plants made ahead of it and dropped behind it, in the scene (for the
// renderer and the tyres) and in the physics world (for the laser).
//
// Once the run is under way, tiles are made on a worker thread a few tiles
// ahead of need, and the tiles left behind are freed there too. A plant
// mesh far from the target line (a neighbouring row, a weed between rows)
// joins the world only when the laser's reach comes near it: its BVH is
// most of a tile's cost, and the laser seldom gets there. None of this
// changes a result: a tile depends on its index alone and joins the world
// at the same step whenever it was made, and a mesh the rays cannot reach
// answers no ray, so every cast answers as with the whole field present.

#include <Eigen/Geometry>
#include <cstdint>
#include <deque>
#include <future>
#include <optional>
#include <vector>

#include "sim/field/field_tiles.hpp"
#include "sim/geometry/triangle_mesh.hpp"
#include "sim/os/background_worker.hpp"
#include "sim/run/field_scene.hpp"
#include "sim/sensor/laser_reach.hpp"
#include "sim/world/physics_world.hpp"

namespace rowsim::run {

class FieldScenery {
 public:
  // Makes scene.tiles from `field`; the scene's line is the target line.
  // `laser` says how far the sensor's rays reach; ahead_m how far ahead of
  // the machine the tiles stand [m, along world x] (field_scene.hpp).
  FieldScenery(field::TiledField field, FieldScene& scene, world::PhysicsWorld& world,
               const sensor::LaserParams& laser, double ahead_m);
  ~FieldScenery();
  FieldScenery(const FieldScenery&) = delete;
  FieldScenery& operator=(const FieldScenery&) = delete;

  // Set-up: makes the tiles from kSceneryBehind_m behind x_m to ahead_m
  // ahead of it [m, world x], and the next tile the run will need, so that
  // the worker starts a tile ahead; half of them on the worker, which
  // starts here (a fork without exec, as a mesh import's, must come before).
  void prepare(double x_m);

  // Keeps the tiles from kSceneryBehind_m behind x_rear_m to ahead_m
  // ahead of x_front_m [m, world x]: those ahead join the world
  // (taken from the worker, or made here if it has not made them), those
  // behind leave it, and the worker is asked for the next ones.
  void keep(double x_rear_m, double x_front_m);

  // Before the rays of a step cast from about X_WS [m, world]: every
  // plant mesh those rays could reach is in the world. Meshes coming near
  // are handed to the worker to be made ready first. The sensor may move
  // up to kStepMotion_m in the step; if it moved further in the last one,
  // every plant mesh of the live tiles joins.
  void admitPlantsNear(const Eigen::Isometry3d& X_WS);
  // Every plant mesh of the live tiles joins the world (rowsim bench's
  // bare world: the whole field's scenery, none left out).
  void admitAllPlants();
  // Waits until the worker has done everything asked of it so far (rowsim
  // bench: nothing runs beside the rays it times).
  void waitForWorker();

 private:
  struct DeferredMesh;
  struct ReadyTile;
  struct LiveTile;
  struct Leftovers;

  ReadyTile makeReadyTile(std::int64_t index) const;
  void addTile(ReadyTile ready);
  ReadyTile takeTile(std::int64_t index);
  void requestAhead(std::int64_t last_live);
  void admit(LiveTile& tile, DeferredMesh& mesh);
  // After tiles joined or left: the lowest scenery and the count of
  // meshes waiting.
  void tilesChanged();

  field::TiledField field_;
  FieldScene& scene_;
  world::PhysicsWorld& world_;
  sensor::LaserFan fan_;
  std::deque<LiveTile> live_;  // each tile of scene_.tiles: its bodies and deferred meshes
  // Tiles asked of the worker (or made at set-up), in index order after
  // the live ones.
  std::deque<std::pair<std::int64_t, std::future<ReadyTile>>> coming_;
  double ahead_m_;          // tiles stand this far ahead of the machine's foremost point [m]
  double lowest_m_ = 0;     // the lowest point of the live tiles' terrain and plants [m, world z]
  int waiting_ = 0;         // the live tiles' plant meshes not yet in the world
  double slack_m_ = 0;      // how far the fan may move before a waiting mesh could come near [m]
  double travelled_m_ = 0;  // how far it has moved, at most, since it was last looked at [m]
  std::optional<Eigen::Isometry3d> last_X_WS_;  // the sensor pose of the last admission
  BackgroundWorker worker_;                     // last: stops before what its jobs use goes
};

}  // namespace rowsim::run
