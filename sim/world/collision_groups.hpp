#pragma once
// Who touches whom in the Bullet world. The machine's bodies (chassis,
// implement) touch nothing: the tractor stands on ray-cast wheels answered
// from the ground's heights (tyre_footprint.hpp), and a large body resting
// on the 5 mm terrain would cost 10,000x in contact generation
// (docs/architecture.md). The fine terrain, the plants and the rig's
// targets exist for the laser's rays, which see everything but the machine.

namespace rowsim::world {

enum CollisionGroup : int {
  kGroundGroup = 1 << 6,     // terrain heightfield, rig floor
  kPlantGroup = 1 << 7,      // soybean plants and weeds
  kRigTargetGroup = 1 << 8,  // V-models and the sliding plate
  kMachineGroup = 1 << 9,    // chassis, implement (collide with nothing)
  kLaserGroup = 1 << 10,     // the laser's rays
};

constexpr int kLaserSees = kGroundGroup | kPlantGroup | kRigTargetGroup;
constexpr int kStaticSeenBy = kLaserGroup;  // mask of terrain, plants, targets

}  // namespace rowsim::world
