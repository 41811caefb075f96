// The field run puts a far plant mesh (a neighbouring row) into the physics
// world only when the laser's reach comes near it (sim/run/
// field_scenery.hpp). That must never cost a hit: every sample's ray is
// checked here against the plants of the live tiles, triangle by
// triangle, and no plant may lie on it before the point the world
// answered. The slide's stroke is too short to follow the driver's wide
// weave, so the fan wanders over the neighbouring rows, whose meshes must
// join.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "sim/run/field_scene.hpp"
#include "sim/run/simulation.hpp"
#include "tests/run/short_run.hpp"

namespace rowsim::run {
namespace {

// Bullet answers in single precision over a few metres of world: a hit
// found this much nearer by the double-precision check is a real miss [m].
constexpr double kBulletRounding_m = 1e-3;

// Distance along the unit ray (origin, direction) to the triangle, or
// infinity (Moller-Trumbore).
double rayTriangle_m(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                     const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a;
  const Eigen::Vector3d ac = c - a;
  const Eigen::Vector3d p = direction.cross(ac);
  const double det = ab.dot(p);
  if (std::abs(det) < 1e-15) return std::numeric_limits<double>::infinity();
  const Eigen::Vector3d s = origin - a;
  const double u = s.dot(p) / det;
  if (u < 0 || u > 1) return std::numeric_limits<double>::infinity();
  const Eigen::Vector3d q = s.cross(ab);
  const double v = direction.dot(q) / det;
  if (v < 0 || u + v > 1) return std::numeric_limits<double>::infinity();
  const double t = ac.dot(q) / det;
  return t >= 0 ? t : std::numeric_limits<double>::infinity();
}

// The nearest plant along the segment and whether it stands off the
// target line (a neighbouring row) [m].
struct PlantHit {
  double distance_m = std::numeric_limits<double>::infinity();
  bool neighbour = false;
};

PlantHit nearestPlant(const FieldScene& scene, const Eigen::Vector3d& origin,
                      const Eigen::Vector3d& direction, double length_m) {
  PlantHit nearest;
  const Eigen::Vector3d end = origin + direction * length_m;
  Eigen::AlignedBox3d segment(origin.cwiseMin(end), origin.cwiseMax(end));
  for (const field::FieldTile& tile : scene.tiles) {
    for (const field::Plant& plant : tile.plants) {
      if (!segment.intersects(geometry::bounds(plant.mesh_W))) continue;
      const auto& v = plant.mesh_W.vertices_m;
      for (const auto& t : plant.mesh_W.triangles) {
        const double d = rayTriangle_m(origin, direction, v[t[0]], v[t[1]], v[t[2]]);
        if (d < nearest.distance_m) nearest = {d, plant.row_offset_m != 0.0};
      }
    }
  }
  return nearest;
}

TEST(PlantAdmission, NoRayPassesAPlantTheWorldLeftOut) {
  const scenario::Scenario s = test::shippedScenario(
      "scenarios/field/soybean_1.5.yaml",
      {"tractor.run_length_m=8", "field.length_m=16", "implement.stroke_mm=10",
       "driver.weave_rms_mm=500", "driver.weave_correlation_m=3"});
  Simulation sim(s);
  const FieldScene* scene = sim.stage().fieldScene();
  ASSERT_NE(scene, nullptr);
  std::int64_t face = -1;
  std::size_t checked = 0;  // samples of the current face already checked
  int samples = 0, neighbour_hits = 0;
  while (!sim.finished()) {
    sim.step();
    const sensor::Scan& scan = sim.scanner().current();
    if (scan.face != face) {
      face = scan.face;
      checked = 0;
    }
    for (; checked < scan.samples.size(); ++checked) {
      const sensor::ScanSample& sample = scan.samples[checked];
      const Eigen::Vector3d ray = sample.hit_W - sample.origin_W;
      const double answered_m = ray.norm();
      const PlantHit plant = nearestPlant(*scene, sample.origin_W, ray / answered_m, answered_m);
      ASSERT_GE(plant.distance_m, answered_m - kBulletRounding_m)
          << "a plant " << answered_m - plant.distance_m << " m before the answer, face " << face
          << ", t = " << sample.t_s << " s";
      ++samples;
      if (plant.neighbour && plant.distance_m < answered_m + kBulletRounding_m) ++neighbour_hits;
    }
  }
  EXPECT_GT(samples, 5000);
  // The fan did reach the neighbouring rows, whose meshes joined late.
  EXPECT_GT(neighbour_hits, 50);
}

}  // namespace
}  // namespace rowsim::run
