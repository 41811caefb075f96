#include "sim/world/physics_world.hpp"

#include <BulletCollision/CollisionShapes/btHeightfieldTerrainShape.h>

#include <algorithm>

#include "sim/world/bullet_eigen.hpp"
#include "sim/world/collision_groups.hpp"

namespace rowsim::world {
namespace {

// Contact manifolds and collision algorithms Bullet keeps in pools made
// with the world. Nothing in either world ever touches (collision_groups:
// the machine's bodies touch nothing, the scenery is only cast at), so
// both pools stay empty. Bullet's default, 4096 of each, is 4.6 MB that
// the pools' constructor writes through page by page: 10 ms of every run's
// start-up, more than a short rig run's whole step loop. Should a pair
// ever touch, Bullet allocates beyond the pool, so the size is speed
// only, never a result.
constexpr int kContactPoolSize = 16;

btDefaultCollisionConstructionInfo smallContactPools() {
  btDefaultCollisionConstructionInfo info;
  info.m_defaultMaxPersistentManifoldPoolSize = kContactPoolSize;
  info.m_defaultMaxCollisionAlgorithmPoolSize = kContactPoolSize;
  return info;
}

}  // namespace

PhysicsWorld::PhysicsWorld(int solver_iterations)
    : config_(std::make_unique<btDefaultCollisionConfiguration>(smallContactPools())),
      dispatcher_(std::make_unique<btCollisionDispatcher>(config_.get())),
      broadphase_(std::make_unique<btDbvtBroadphase>()),
      solver_(std::make_unique<btSequentialImpulseConstraintSolver>()),
      dynamics_(std::make_unique<btDiscreteDynamicsWorld>(dispatcher_.get(), broadphase_.get(),
                                                          solver_.get(), config_.get())),
      scenery_dispatcher_(std::make_unique<btCollisionDispatcher>(config_.get())),
      scenery_broadphase_(std::make_unique<btDbvtBroadphase>()),
      scenery_(std::make_unique<btCollisionWorld>(scenery_dispatcher_.get(),
                                                  scenery_broadphase_.get(), config_.get())),
      rays_([this](const RayQuery& ray) { return cast(ray); }) {
  dynamics_->setGravity(btVector3(0, 0, -9.81f));
  // The machine's joints (a 200 kg implement cantilevered off a slider)
  // converge with the iterations the scenario chose (docs/performance.md).
  dynamics_->getSolverInfo().m_numIterations = solver_iterations;
  // A fixed machine body (the rig's frame) never moves: Bullet need not
  // recompute its bounding box every step.
  dynamics_->setForceUpdateAllAabbs(false);
}

PhysicsWorld::~PhysicsWorld() {
  rays_.settle();
  for (auto& a : actions_) dynamics_->removeAction(a.get());
  for (auto& c : constraints_) dynamics_->removeConstraint(c.get());
  for (auto& b : bodies_) {
    if (b.in_scenery) {
      scenery_->removeCollisionObject(b.body.get());
    } else {
      dynamics_->removeRigidBody(b.body.get());
    }
  }
}

btRigidBody* PhysicsWorld::addBody(Room room, std::unique_ptr<btCollisionShape> shape,
                                   double mass_kg, const btVector3& inertia, const btTransform& X_W,
                                   int group, int mask, std::unique_ptr<btTriangleMesh> mesh) {
  OwnedBody owned;
  owned.mesh = std::move(mesh);
  owned.motion = std::make_unique<btDefaultMotionState>(X_W);
  btRigidBody::btRigidBodyConstructionInfo info(static_cast<btScalar>(mass_kg), owned.motion.get(),
                                                shape.get(), inertia);
  owned.shape = std::move(shape);
  owned.body = std::make_unique<btRigidBody>(info);
  btRigidBody* raw = owned.body.get();
  if (room == Room::kScenery) {
    rays_.settle();
    scenery_->addCollisionObject(raw, group, mask);
    owned.in_scenery = true;
  } else {
    dynamics_->addRigidBody(raw, group, mask);
  }
  bodies_.push_back(std::move(owned));
  return raw;
}

PhysicsWorld::OwnedBody PhysicsWorld::detachStatic(btRigidBody* body) {
  const auto it = std::find_if(bodies_.begin(), bodies_.end(),
                               [body](const OwnedBody& owned) { return owned.body.get() == body; });
  if (it == bodies_.end() || !it->in_scenery) return {};
  rays_.settle();
  scenery_->removeCollisionObject(body);
  OwnedBody detached = std::move(*it);
  bodies_.erase(it);
  return detached;
}

StaticShape terrainShape(const field::HeightGrid& grid) {
  const float z_min = grid.minZ();
  const float z_max = grid.maxZ();
  auto shape = std::make_unique<btHeightfieldTerrainShape>(grid.nx, grid.ny, grid.z_m.data(), z_min,
                                                           z_max, 2, false);
  const auto spacing = static_cast<btScalar>(grid.spacing_m);
  shape->setLocalScaling(btVector3(spacing, spacing, 1));
  // Ray tests walk the grid cell by cell; the accelerator's min/max chunks
  // more than double their speed (platform notes).
  shape->buildAccelerator();
  // Bullet centres a heightfield on its grid and on its height range.
  const btVector3 centre(static_cast<btScalar>(grid.x0_m + 0.5 * (grid.nx - 1) * grid.spacing_m),
                         static_cast<btScalar>(grid.y0_m + 0.5 * (grid.ny - 1) * grid.spacing_m),
                         0.5f * (z_min + z_max));
  StaticShape out;
  out.shape = std::move(shape);
  out.X_W = btTransform::getIdentity();
  out.X_W.setOrigin(centre);
  out.group = kGroundGroup;
  return out;
}

namespace {
std::unique_ptr<btTriangleMesh> toBulletMesh(const geometry::TriangleMesh& mesh) {
  auto out = std::make_unique<btTriangleMesh>(true, false);
  for (const auto& t : mesh.triangles) {
    out->addTriangle(toBt(mesh.vertices_m[t[0]]), toBt(mesh.vertices_m[t[1]]),
                     toBt(mesh.vertices_m[t[2]]), false);
  }
  return out;
}
}  // namespace

std::optional<StaticShape> staticMeshShape(const geometry::TriangleMesh& mesh_W, int group) {
  if (mesh_W.triangles.empty()) return std::nullopt;
  StaticShape out;
  out.mesh = toBulletMesh(mesh_W);
  out.shape = std::make_unique<btBvhTriangleMeshShape>(out.mesh.get(), true);
  out.X_W = btTransform::getIdentity();
  out.group = group;
  return out;
}

btRigidBody* PhysicsWorld::addStatic(StaticShape shape) {
  return addBody(Room::kScenery, std::move(shape.shape), 0.0, btVector3(0, 0, 0), shape.X_W,
                 shape.group, kStaticSeenBy, std::move(shape.mesh));
}

btRigidBody* PhysicsWorld::addTerrain(const field::HeightGrid& grid) {
  return addStatic(terrainShape(grid));
}

btRigidBody* PhysicsWorld::addStaticMesh(const geometry::TriangleMesh& mesh_W, int group) {
  std::optional<StaticShape> shape = staticMeshShape(mesh_W, group);
  return shape ? addStatic(std::move(*shape)) : nullptr;
}

btRigidBody* PhysicsWorld::addKinematicMesh(const geometry::TriangleMesh& mesh_M, int group,
                                            const Eigen::Isometry3d& X_WM) {
  auto mesh = toBulletMesh(mesh_M);
  auto shape = std::make_unique<btBvhTriangleMeshShape>(mesh.get(), true);
  btRigidBody* body = addBody(Room::kScenery, std::move(shape), 0.0, btVector3(0, 0, 0), toBt(X_WM),
                              group, kStaticSeenBy, std::move(mesh));
  body->setCollisionFlags(body->getCollisionFlags() | btCollisionObject::CF_KINEMATIC_OBJECT);
  return body;
}

void PhysicsWorld::setKinematicPose(btRigidBody* body, const Eigen::Isometry3d& X_WM) {
  rays_.settle();
  const btTransform X = toBt(X_WM);
  body->setWorldTransform(X);
  body->getMotionState()->setWorldTransform(X);
  // Nothing steps the scenery's world: its bounding box follows here.
  scenery_->updateSingleAabb(body);
}

btRigidBody* PhysicsWorld::addMachineBody(double mass_kg, const Eigen::Vector3d& inertia_diag_kg_m2,
                                          const Eigen::Vector3d& box_half_extents_m,
                                          const Eigen::Isometry3d& X_W_com) {
  auto shape = std::make_unique<btBoxShape>(toBt(box_half_extents_m));
  btRigidBody* body = addBody(Room::kMachine, std::move(shape), mass_kg, toBt(inertia_diag_kg_m2),
                              toBt(X_W_com), kMachineGroup, 0);
  body->setActivationState(DISABLE_DEACTIVATION);
  return body;
}

btRigidBody* PhysicsWorld::addFixedMachineBody(const Eigen::Isometry3d& X_W) {
  auto shape = std::make_unique<btSphereShape>(0.01f);
  return addBody(Room::kMachine, std::move(shape), 0.0, btVector3(0, 0, 0), toBt(X_W),
                 kMachineGroup, 0);
}

void PhysicsWorld::addConstraint(std::unique_ptr<btTypedConstraint> constraint) {
  dynamics_->addConstraint(constraint.get(), true);
  constraints_.push_back(std::move(constraint));
}

void PhysicsWorld::addVehicle(std::unique_ptr<btActionInterface> vehicle) {
  dynamics_->addAction(vehicle.get());
  actions_.push_back(std::move(vehicle));
}

RayAnswer PhysicsWorld::cast(const RayQuery& ray) {
  if (probe_ != nullptr) probe_->castBegins();
  const btVector3 from = toBt(ray.origin_W);
  const btVector3 to = toBt(Eigen::Vector3d(ray.origin_W + ray.direction_W * ray.max_m));
  btCollisionWorld::ClosestRayResultCallback hit(from, to);
  hit.m_collisionFilterGroup = kLaserGroup;
  hit.m_collisionFilterMask = ray.mask;
  scenery_->rayTest(from, to, hit);
  RayAnswer answer;
  if (hit.hasHit()) {
    answer.hit = true;
    answer.distance_m = static_cast<double>(hit.m_closestHitFraction) * ray.max_m;
  }
  if (probe_ != nullptr) probe_->castEnds();
  return answer;
}

RayAnswer PhysicsWorld::castRay(const Eigen::Vector3d& origin_W, const Eigen::Vector3d& direction_W,
                                double max_m, int mask) {
  const RayQuery ray{origin_W, direction_W, max_m, mask};
  if (probe_ != nullptr) probe_->rayAsked(ray);
  rays_.settle();
  return cast(ray);
}

void PhysicsWorld::castRaysOnThread() { rays_.castOnOwnThread(); }

std::int64_t PhysicsWorld::askRay(const RayQuery& ray) {
  if (probe_ != nullptr) probe_->rayAsked(ray);
  return rays_.ask(ray);
}

void PhysicsWorld::step(double dt_s) {
  if (probe_ != nullptr) probe_->stepBegins();
  dynamics_->stepSimulation(static_cast<btScalar>(dt_s), 1, static_cast<btScalar>(dt_s));
  if (probe_ != nullptr) probe_->stepEnds();
}

}  // namespace rowsim::world
