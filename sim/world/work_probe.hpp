#pragma once
// What a bench may watch of the world's work (rowsim bench): PhysicsWorld
// calls a probe around each Bullet step and each ray's cast, and with each
// ray asked. The world itself reads no clock and keeps nothing of it.

#include "sim/world/ray_query.hpp"

namespace rowsim::world {

class WorkProbe {
 public:
  virtual ~WorkProbe() = default;
  // Around PhysicsWorld::step's Bullet step, on the stepping thread.
  virtual void stepBegins() {}
  virtual void stepEnds() {}
  // Around one ray's cast through the scenery, on whichever thread casts it
  // (the rays' own thread after castRaysOnThread).
  virtual void castBegins() {}
  virtual void castEnds() {}
  // Each ray asked (askRay) or cast at once (castRay), in order, on the
  // stepping thread.
  virtual void rayAsked(const RayQuery&) {}
};

}  // namespace rowsim::world
