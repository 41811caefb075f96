#pragma once
// The Bullet world: owns Bullet's objects and the static scenery (terrain,
// plants, rig floor), steps with an explicit fixed step, and answers ray
// queries for the laser.
//
// Two Bullet worlds inside: the machine's bodies, which touch nothing, in a
// dynamics world, and what the laser sees in a collision world of its own.
// The laser's rays can then be cast on a thread of their own while the
// machine steps (castRaysOnThread); every change to the scenery waits for
// the rays asked before it, so the answers are those of casts made in turn.

#include <btBulletDynamicsCommon.h>

#include <Eigen/Geometry>
#include <memory>
#include <optional>
#include <vector>

#include "sim/core/ray_answer.hpp"
#include "sim/field/terrain.hpp"
#include "sim/geometry/triangle_mesh.hpp"
#include "sim/world/ray_query.hpp"
#include "sim/world/ray_queue.hpp"
#include "sim/world/work_probe.hpp"

namespace rowsim::world {

// A static body's shape made apart from any world, with Bullet's search
// structures built (a heightfield's min/max chunks, a mesh's bounding volume
// hierarchy): the costly part of adding scenery, which a worker thread may
// do while the world steps. PhysicsWorld::addStatic puts it in a world.
struct StaticShape {
  std::unique_ptr<btTriangleMesh> mesh;     // null unless the shape is a triangle mesh
  std::unique_ptr<btCollisionShape> shape;  // refers to mesh, or to a heightfield's grid
  btTransform X_W;                          // the shape's pose [m, world]
  int group = 0;                            // its collision group (collision_groups.hpp)
};

// The terrain, or a tile of it, as a static heightfield (the grid must
// outlive the shape and any body made of it, and keep its heights where
// they are: a moved std::vector keeps its buffer).
StaticShape terrainShape(const field::HeightGrid& grid);
// A static triangle mesh given in the world frame (plants, rig floor);
// nothing for a mesh without triangles.
std::optional<StaticShape> staticMeshShape(const geometry::TriangleMesh& mesh_W, int group);

class PhysicsWorld {
 public:
  // solver_iterations: Bullet's sequential-impulse iterations per step [-, >= 1].
  explicit PhysicsWorld(int solver_iterations);
  ~PhysicsWorld();
  PhysicsWorld(const PhysicsWorld&) = delete;
  PhysicsWorld& operator=(const PhysicsWorld&) = delete;

  btDiscreteDynamicsWorld& dynamics() { return *dynamics_; }

  // A body and what it is made of, destroyed body first (members in reverse).
  struct OwnedBody {
    std::unique_ptr<btTriangleMesh> mesh;  // null unless the shape is a triangle mesh
    std::unique_ptr<btCollisionShape> shape;
    std::unique_ptr<btMotionState> motion;
    std::unique_ptr<btRigidBody> body;
    bool in_scenery = false;  // in the laser's world (else the machine's)
  };

  // A static body of the shape, seen by the laser's rays.
  btRigidBody* addStatic(StaticShape shape);
  // addStatic of terrainShape(grid) (the grid must outlive the body: until
  // the body detachStatic hands over is freed, or the world's end).
  btRigidBody* addTerrain(const field::HeightGrid& grid);
  // addStatic of staticMeshShape; null for a mesh without triangles.
  btRigidBody* addStaticMesh(const geometry::TriangleMesh& mesh_W, int group);
  // Takes a body that addStatic made out of the world and hands it over
  // (scenery the machine has left behind): freeing a tile's meshes and
  // BVHs costs more than making the world forget them, so the caller may
  // free them on another thread. Empty for a body this world does not own.
  OwnedBody detachStatic(btRigidBody* body);
  // A kinematic triangle mesh seen by the laser's rays (its frame M posed
  // by setKinematicPose).
  btRigidBody* addKinematicMesh(const geometry::TriangleMesh& mesh_M, int group,
                                const Eigen::Isometry3d& X_WM);
  void setKinematicPose(btRigidBody* body, const Eigen::Isometry3d& X_WM);

  // A dynamic body that touches nothing (the machine's parts); the body's
  // frame is its centre of mass.
  btRigidBody* addMachineBody(double mass_kg, const Eigen::Vector3d& inertia_diag_kg_m2,
                              const Eigen::Vector3d& box_half_extents_m,
                              const Eigen::Isometry3d& X_W_com);
  // A static body that touches nothing (the rig's fixed frame).
  btRigidBody* addFixedMachineBody(const Eigen::Isometry3d& X_W);

  void addConstraint(std::unique_ptr<btTypedConstraint> constraint);
  void addVehicle(std::unique_ptr<btActionInterface> vehicle);

  // First hit along a ray among the groups in `mask`, cast now (after the
  // rays asked before it).
  RayAnswer castRay(const Eigen::Vector3d& origin_W, const Eigen::Vector3d& direction_W,
                    double max_m, int mask);

  // The laser's rays asked in turn and answered later (RayQueue): cast at
  // once, or, after castRaysOnThread(), on a thread of their own while the
  // world steps. Worth it where the scenery changes now and then (a
  // field's tiles), not every step (a rig's moving target).
  void castRaysOnThread();
  std::int64_t askRay(const RayQuery& ray);  // the ray's number, from 0
  RayAnswer rayAnswer(std::int64_t n) { return rays_.answer(n); }
  // Returns once every ray asked is answered (before what the scenery's
  // shapes read, a terrain grid, goes).
  void settleRays() { rays_.settle(); }
  // Hands the rays asked so far to their thread now (RayQueue::flush).
  void flushRays() { rays_.flush(); }

  // One fixed step of dt_s, passed to Bullet explicitly (one substep).
  void step(double dt_s);

  // Has `probe` watch every step and ray from now on (null: none), as
  // rowsim bench times Bullet's share of a run and records its rays. Set
  // it before the first step; it must outlive the world's last ray
  // (settleRays).
  void watchWork(WorkProbe* probe) { probe_ = probe; }

 private:
  enum class Room { kMachine, kScenery };
  btRigidBody* addBody(Room room, std::unique_ptr<btCollisionShape> shape, double mass_kg,
                       const btVector3& inertia, const btTransform& X_W, int group, int mask,
                       std::unique_ptr<btTriangleMesh> mesh = nullptr);
  // One ray through the scenery (on whichever thread casts it).
  RayAnswer cast(const RayQuery& ray);

  std::unique_ptr<btDefaultCollisionConfiguration> config_;
  std::unique_ptr<btCollisionDispatcher> dispatcher_;
  std::unique_ptr<btDbvtBroadphase> broadphase_;
  std::unique_ptr<btSequentialImpulseConstraintSolver> solver_;
  std::unique_ptr<btDiscreteDynamicsWorld> dynamics_;  // the machine's bodies
  std::unique_ptr<btCollisionDispatcher> scenery_dispatcher_;
  std::unique_ptr<btDbvtBroadphase> scenery_broadphase_;
  std::unique_ptr<btCollisionWorld> scenery_;  // what the laser sees
  std::vector<OwnedBody> bodies_;
  std::vector<std::unique_ptr<btTypedConstraint>> constraints_;
  std::vector<std::unique_ptr<btActionInterface>> actions_;
  WorkProbe* probe_ = nullptr;  // called on the stepping thread and where rays are cast
  // Last: its thread reads the scenery, so it stops before the rest goes.
  RayQueue rays_;
};

}  // namespace rowsim::world
