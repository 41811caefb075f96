#include "sim/run/field_scenery.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <tuple>
#include <utility>
#include <vector>

#include "sim/os/interrupt.hpp"
#include "sim/sensor/laser_reach.hpp"
#include "sim/world/collision_groups.hpp"

namespace rowsim::run {
namespace {

constexpr double kPlantChunk_m = 1.0;  // plants merged into one static mesh per row and metre
// A chunk's mesh is cut after this many triangles: Bullet builds one mesh's
// BVH in one call that no signal interrupts (about 50 ms for this many), and
// a surveyed field may stand thousands of plants in a metre. A soybean row's
// metre (10 plants of about a thousand triangles) stays one mesh.
constexpr std::size_t kMaxChunkTriangles = 100000;
// Plants whose meshes are merged between two looks at the interrupt flag
// (about a millisecond of work).
constexpr std::size_t kPlantsBetweenInterruptChecks = 256;
// Plant meshes within this distance across of the target line join the
// world with their tile; farther ones wait for the laser [m]. The sensor
// rides over the target row and its fan reaches about 0.25 m either side
// at the soil, so the target row's canopy is in and the neighbours'
// (0.45 m and more off at 600 mm rows) are out.
constexpr double kEagerBand_m = 0.35;
// How far the sensor (any point of its fan) may move in one physics step
// [m]: 0.05 m is 10 m/s at the slowest physics rate, 200 Hz.
constexpr double kStepMotion_m = 0.05;
// A deferred mesh is handed to the worker when the fan's reach comes this
// near it [m], so it is usually ready when the fan arrives: the sensor
// crosses 0.08 m in 0.4 s at 0.2 m/s, the worker makes a mesh's BVH in
// about 2 ms. (Nearer than the neighbouring rows' canopy from a sensor over
// its row: 0.25 m more reach would make them all.)
constexpr double kAdmitAhead_m = 0.08;
// Tiles asked of the worker beyond the live ones.
constexpr std::int64_t kTilesAhead = 2;

}  // namespace

// A plant mesh not yet in the world, and its shape while being made.
struct FieldScenery::DeferredMesh {
  Eigen::AlignedBox3d box_W;                             // its bounds [m, world]
  geometry::TriangleMesh mesh_W;                         // [m, world]
  std::future<std::optional<world::StaticShape>> shape;  // valid once asked of the worker
  bool joined = false;
};

// A tile and the Bullet shapes of its terrain and near plants, ready to
// join the world; the far plants' meshes wait.
struct FieldScenery::ReadyTile {
  field::FieldTile tile;
  std::vector<world::StaticShape> shapes;  // the heightfield refers to tile.terrain's heights
  std::vector<DeferredMesh> deferred;
  double lowest_m = 0;  // the lowest point of its terrain and plants [m, world z]
};

struct FieldScenery::LiveTile {
  std::vector<btRigidBody*> bodies;
  std::vector<DeferredMesh> deferred;
  double lowest_m = 0;
};

// What a dropped tile held, freed on the worker: bodies first (the
// heightfield refers to the tile's heights), members in reverse.
struct FieldScenery::Leftovers {
  field::FieldTile tile;
  std::vector<DeferredMesh> deferred;
  std::vector<world::PhysicsWorld::OwnedBody> bodies;
};

FieldScenery::FieldScenery(field::TiledField field, FieldScene& scene, world::PhysicsWorld& world,
                           const sensor::LaserParams& laser, double ahead_m)
    : field_(std::move(field)), scene_(scene), world_(world), fan_(laser), ahead_m_(ahead_m) {}

FieldScenery::~FieldScenery() = default;

void FieldScenery::prepare(double x_m) {
  const std::int64_t first = field_.tileIndexAt(x_m - kSceneryBehind_m);
  const std::int64_t last = field_.tileIndexAt(x_m + ahead_m_);
  const std::int64_t next = std::min(last + 1, field_.tileCount() - 1);
  // Each tile is a function of the seed and its index alone: the worker
  // makes every other one while this thread makes the rest, and they join
  // the world in index order, as if one thread had made them all.
  std::vector<std::future<ReadyTile>> tiles;  // first .. next
  for (std::int64_t index = first; index <= next; ++index) {
    tiles.push_back((index - first) % 2 == 1
                        ? worker_.post([this, index] { return makeReadyTile(index); })
                        : std::future<ReadyTile>());
  }
  for (std::int64_t index = first; index <= next; index += 2) {
    std::promise<ReadyTile> made;
    made.set_value(makeReadyTile(index));
    tiles[static_cast<std::size_t>(index - first)] = made.get_future();
  }
  for (std::int64_t index = first; index <= last; ++index) {
    addTile(tiles[static_cast<std::size_t>(index - first)].get());
  }
  tilesChanged();
  // The next tile the run will need, so that the worker starts a tile ahead.
  if (next > last) coming_.emplace_back(next, std::move(tiles.back()));
}

void FieldScenery::keep(double x_rear_m, double x_front_m) {
  const std::int64_t first = field_.tileIndexAt(x_rear_m - kSceneryBehind_m);
  const std::int64_t last = field_.tileIndexAt(x_front_m + ahead_m_);
  bool changed = false;
  while (!scene_.tiles.empty() && scene_.tiles.front().index < first) {
    changed = true;
    Leftovers left{std::move(scene_.tiles.front()), std::move(live_.front().deferred), {}};
    for (btRigidBody* body : live_.front().bodies) left.bodies.push_back(world_.detachStatic(body));
    scene_.tiles.pop_front();
    live_.pop_front();
    worker_.post([left = std::move(left)] {});  // freed with the job, on the worker
  }
  std::int64_t next = scene_.tiles.empty() ? first : scene_.tiles.back().index + 1;
  for (; next <= last; ++next, changed = true) addTile(takeTile(next));
  requestAhead(next - 1);
  if (changed) tilesChanged();
}

FieldScenery::ReadyTile FieldScenery::takeTile(std::int64_t index) {
  while (!coming_.empty() && coming_.front().first < index) coming_.pop_front();  // overtaken
  if (!coming_.empty() && coming_.front().first == index) {
    ReadyTile ready = coming_.front().second.get();
    coming_.pop_front();
    return ready;
  }
  return makeReadyTile(index);
}

void FieldScenery::requestAhead(std::int64_t last_live) {
  std::int64_t next = coming_.empty() ? last_live + 1 : coming_.back().first + 1;
  for (; next <= std::min(last_live + kTilesAhead, field_.tileCount() - 1); ++next) {
    coming_.emplace_back(next, worker_.post([this, next] { return makeReadyTile(next); }));
  }
}

FieldScenery::ReadyTile FieldScenery::makeReadyTile(std::int64_t index) const {
  ReadyTile ready{field_.makeTile(index), {}, {}, 0};
  ready.shapes.push_back(world::terrainShape(ready.tile.terrain));
  ready.lowest_m = ready.tile.terrain.minZ();
  // One static mesh per row and metre keeps the broadphase small while
  // each mesh's own BVH stays shallow.
  // Keyed by (metre, row or weed band, part of a full metre).
  std::map<std::tuple<long, long, int>, geometry::TriangleMesh> chunks;
  std::map<std::pair<long, long>, int> current_part;
  // A tile of many plants takes seconds: a signal is honoured between them.
  std::size_t appended = 0;
  for (const field::Plant& plant : ready.tile.plants) {
    if (++appended % kPlantsBetweenInterruptChecks == 0) throwIfInterrupted();
    const long cx = static_cast<long>(std::floor(plant.base_W.x() / kPlantChunk_m));
    const long cy = static_cast<long>(std::lround(plant.row_offset_m * 10.0));
    const std::pair<long, long> metre{cx, plant.weed ? 1000 + cy : cy};
    int& part = current_part[metre];
    geometry::TriangleMesh* chunk = &chunks[{metre.first, metre.second, part}];
    if (chunk->triangles.size() >= kMaxChunkTriangles) {
      ++part;
      chunk = &chunks[{metre.first, metre.second, part}];
    }
    geometry::appendMesh(*chunk, plant.mesh_W);
  }
  for (auto& [key, mesh] : chunks) {
    throwIfInterrupted();
    if (mesh.triangles.empty()) continue;
    const Eigen::AlignedBox3d box_W = geometry::bounds(mesh);
    ready.lowest_m = std::min(ready.lowest_m, box_W.min().z());
    const double line_y_m = scene_.line.y_m(box_W.center().x());
    const double across_m = std::max({0.0, box_W.min().y() - line_y_m, line_y_m - box_W.max().y()});
    if (across_m <= kEagerBand_m) {
      ready.shapes.push_back(*world::staticMeshShape(mesh, world::kPlantGroup));
    } else {
      ready.deferred.push_back({box_W, std::move(mesh), {}, false});
    }
  }
  return ready;
}

// The tile's heights move with it (a moved vector keeps its buffer), so
// its heightfield shape still refers to them.
void FieldScenery::addTile(ReadyTile ready) {
  scene_.tiles.push_back(std::move(ready.tile));
  LiveTile live{{}, std::move(ready.deferred), ready.lowest_m};
  for (world::StaticShape& shape : ready.shapes)
    live.bodies.push_back(world_.addStatic(std::move(shape)));
  live_.push_back(std::move(live));
}

void FieldScenery::tilesChanged() {
  slack_m_ = 0;  // new meshes, a new floor: look at them at the next step
  lowest_m_ = std::numeric_limits<double>::infinity();
  waiting_ = 0;
  for (const LiveTile& tile : live_) {
    lowest_m_ = std::min(lowest_m_, tile.lowest_m);
    for (const DeferredMesh& mesh : tile.deferred) waiting_ += mesh.joined ? 0 : 1;
  }
}

void FieldScenery::admitPlantsNear(const Eigen::Isometry3d& X_WS) {
  // How far any point of the fan's hull moved since the last step, at most [m]:
  // |R v - R' v| <= |R - R'| (Frobenius) for |v| <= 1.
  double moved_m = 0;
  if (last_X_WS_) {
    moved_m = (X_WS.translation() - last_X_WS_->translation()).norm() +
              fan_.radius_m() * (X_WS.linear() - last_X_WS_->linear()).norm();
  }
  last_X_WS_ = X_WS;
  if (waiting_ == 0) return;
  const bool everything = moved_m > kStepMotion_m;
  // The fan's reach moves no farther than its points: until it has moved
  // the slack, no waiting mesh can have come near.
  travelled_m_ += moved_m;
  if (!everything && travelled_m_ < slack_m_) return;
  travelled_m_ = 0;
  slack_m_ = std::numeric_limits<double>::infinity();

  const Eigen::AlignedBox3d reach_W = fan_.reach_W(X_WS, lowest_m_);
  for (LiveTile& tile : live_) {
    for (DeferredMesh& mesh : tile.deferred) {
      if (mesh.joined) continue;
      // The gap to the mesh along the axis that separates them most [m].
      const double gap_m =
          reach_W.isEmpty()
              ? std::numeric_limits<double>::infinity()
              : std::max(0.0, std::max((mesh.box_W.min() - reach_W.max()).maxCoeff(),
                                       (reach_W.min() - mesh.box_W.max()).maxCoeff()));
      if (everything || gap_m <= kStepMotion_m) {
        admit(tile, mesh);
        continue;
      }
      if (!mesh.shape.valid()) {
        if (gap_m <= kStepMotion_m + kAdmitAhead_m) {
          const geometry::TriangleMesh* mesh_W = &mesh.mesh_W;  // freed after this job (in order)
          mesh.shape = worker_.post(
              [mesh_W] { return world::staticMeshShape(*mesh_W, world::kPlantGroup); });
        } else {
          slack_m_ = std::min(slack_m_, gap_m - kStepMotion_m - kAdmitAhead_m);
        }
      }
      slack_m_ = std::min(slack_m_, gap_m - kStepMotion_m);
    }
  }
  if (reach_W.isEmpty()) slack_m_ = 0;  // a sensor below the scenery: look again each step
}

void FieldScenery::waitForWorker() {
  worker_.post([] {}).wait();
}  // jobs run in order

void FieldScenery::admitAllPlants() {
  for (LiveTile& tile : live_) {
    for (DeferredMesh& mesh : tile.deferred) {
      if (!mesh.joined) admit(tile, mesh);
    }
  }
}

// The body stays with its tile's bodies and leaves with them.
void FieldScenery::admit(LiveTile& tile, DeferredMesh& mesh) {
  std::optional<world::StaticShape> shape =
      mesh.shape.valid() ? mesh.shape.get()
                         : world::staticMeshShape(mesh.mesh_W, world::kPlantGroup);
  mesh.joined = true;
  --waiting_;
  if (shape) tile.bodies.push_back(world_.addStatic(std::move(*shape)));
}

}  // namespace rowsim::run
