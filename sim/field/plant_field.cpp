#include "sim/field/plant_field.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

#include "sim/core/input_error.hpp"
#include "sim/field/plant_mesh.hpp"
#include "sim/field/plant_shapes.hpp"
#include "sim/field/random_draws.hpp"
#include "sim/field/spec_checks.hpp"

namespace rowsim::field {
namespace {

constexpr double kMaxPlants =
    1e6;  // far beyond a trial plot (crops or weeds); more means a unit mistake
constexpr std::uint64_t kCropStream = 0;
constexpr std::uint64_t kWeedStream = 1;

double slotsPerRow(const PlantFieldSpec& spec) {
  // The tolerance keeps the slot at x_end when x_end lies on a multiple of the spacing.
  return std::floor((spec.x_end_m - spec.x_begin_m) / spec.spacing_m + 1e-9) + 1.0;
}

// Width of the strip between the outermost rows that weeds are strewn over [m].
double weedStripWidth_m(const PlantFieldSpec& spec) {
  if (spec.row_offsets_m.empty()) return 0.0;
  const auto [lowest, highest] =
      std::minmax_element(spec.row_offsets_m.begin(), spec.row_offsets_m.end());
  return *highest - *lowest;
}

void checkSpec(const PlantFieldSpec& spec) {
  checkTargetLine(spec.line, "PlantFieldSpec");
  for (std::size_t i = 0; i < spec.row_offsets_m.size(); ++i) {
    requireFinite("PlantFieldSpec.row_offsets_m[" + std::to_string(i) + "]", spec.row_offsets_m[i]);
  }
  requireFinite("PlantFieldSpec.x_begin_m", spec.x_begin_m);
  requireThat(std::isfinite(spec.x_end_m) && spec.x_end_m > spec.x_begin_m,
              "PlantFieldSpec.x_end_m", "finite and > x_begin_m", spec.x_end_m);
  requirePositive("PlantFieldSpec.spacing_m", spec.spacing_m);
  requireThat(slotsPerRow(spec) * static_cast<double>(spec.row_offsets_m.size()) <= kMaxPlants,
              "PlantFieldSpec.spacing_m", "coarse enough for at most 1e6 plant slots",
              spec.spacing_m);
  requireNonNegative("PlantFieldSpec.scatter_along_m", spec.scatter_along_m);
  requireNonNegative("PlantFieldSpec.scatter_across_m", spec.scatter_across_m);
  requireFraction("PlantFieldSpec.gap_probability", spec.gap_probability);
  requirePositive("PlantFieldSpec.height_m", spec.height_m);
  requirePositive("PlantFieldSpec.leaf_width_m", spec.leaf_width_m);
  requireNonNegative("PlantFieldSpec.size_variation", spec.size_variation);
  requireNonNegative("PlantFieldSpec.weeds_per_m2", spec.weeds_per_m2);
  requireThat(
      spec.weeds_per_m2 * (spec.x_end_m - spec.x_begin_m) * weedStripWidth_m(spec) <= kMaxPlants,
      "PlantFieldSpec.weeds_per_m2", "low enough for at most 1e6 weeds expected",
      spec.weeds_per_m2);
  requirePositive("PlantFieldSpec.weed_height_m", spec.weed_height_m);
  requirePositive("PlantFieldSpec.weed_width_m", spec.weed_width_m);
  requireNonNegative("PlantFieldSpec.weed_row_clearance_m", spec.weed_row_clearance_m);
}

// The template leaflet and its length along +x from the petiole [m, frame L].
struct Leaflet {
  geometry::TriangleMesh mesh_L;
  double length_m = 0.0;
};

Leaflet loadLeaflet(const std::filesystem::path& file) {
  Leaflet leaflet;
  leaflet.mesh_L = geometry::loadTriangleMesh(file);
  leaflet.length_m = geometry::bounds(leaflet.mesh_L).max().x();
  if (!(leaflet.length_m > 0.0)) {
    throw InputError(file,
                     "a leaflet template must extend along +x from its petiole at the origin");
  }
  return leaflet;
}

Plant placePlant(const PlantShape& shape, const Leaflet& leaflet, const Eigen::Vector2d& foot_xy_W,
                 const std::function<double(double, double)>& ground_z_m) {
  Plant plant;
  plant.base_W =
      Eigen::Vector3d(foot_xy_W.x(), foot_xy_W.y(), ground_z_m(foot_xy_W.x(), foot_xy_W.y()));
  plant.mesh_W = buildPlantMesh(shape, leaflet.mesh_L, leaflet.length_m);
  for (Eigen::Vector3d& p : plant.mesh_W.vertices_m)
    p += plant.base_W;  // frame P is the world's, moved to the foot
  return plant;
}

void addCrop(const PlantFieldSpec& spec, const Leaflet& leaflet,
             const std::function<double(double, double)>& ground_z_m, std::uint64_t seed,
             std::vector<Plant>& plants) {
  std::mt19937_64 rng(substreamSeed(seed, kCropStream));
  StandardNormal normal;
  const auto slots = static_cast<long>(slotsPerRow(spec));
  for (const double row_offset_m : spec.row_offsets_m) {
    for (long slot = 0; slot < slots; ++slot) {
      if (uniform01(rng) < spec.gap_probability) continue;
      const double x_m =
          spec.x_begin_m + slot * spec.spacing_m + spec.scatter_along_m * normal(rng);
      const double offset_m = row_offset_m + spec.scatter_across_m * normal(rng);
      const PlantShape shape =
          sampleSoybeanShape(spec.height_m, spec.leaf_width_m, spec.size_variation, rng, normal);
      plants.push_back(
          placePlant(shape, leaflet, pointBesideLine(spec.line, x_m, offset_m), ground_z_m));
      plants.back().row_offset_m = row_offset_m;
    }
  }
}

void addWeeds(const PlantFieldSpec& spec, const Leaflet& leaflet,
              const std::function<double(double, double)>& ground_z_m, std::uint64_t seed,
              std::vector<Plant>& plants) {
  const double strip_width_m = weedStripWidth_m(spec);
  if (strip_width_m == 0.0 || spec.weeds_per_m2 == 0.0) return;
  const double lowest_offset_m =
      *std::min_element(spec.row_offsets_m.begin(), spec.row_offsets_m.end());
  const auto onARow = [&spec](double offset_m) {
    return std::any_of(spec.row_offsets_m.begin(), spec.row_offsets_m.end(), [&](double row_m) {
      return std::abs(offset_m - row_m) < spec.weed_row_clearance_m;
    });
  };
  // A Poisson process over the whole strip, thinned by the row bands, is a
  // Poisson process of the same density on what remains.
  std::mt19937_64 rng(substreamSeed(seed, kWeedStream));
  StandardNormal normal;
  const double rate_per_m = spec.weeds_per_m2 * strip_width_m;
  for (double x_m = spec.x_begin_m;;) {
    x_m += -std::log(1.0 - uniform01(rng)) / rate_per_m;  // exponential gap along the line
    if (x_m > spec.x_end_m) break;
    const double offset_m = lowest_offset_m + strip_width_m * uniform01(rng);
    if (onARow(offset_m)) continue;
    const PlantShape shape =
        sampleWeedShape(spec.weed_height_m, spec.weed_width_m, spec.size_variation, rng, normal);
    plants.push_back(
        placePlant(shape, leaflet, pointBesideLine(spec.line, x_m, offset_m), ground_z_m));
    plants.back().weed = true;
    plants.back().row_offset_m = offset_m;
  }
}

}  // namespace

std::vector<Plant> generatePlants(const PlantFieldSpec& spec,
                                  const std::function<double(double x_m, double y_m)>& ground_z_m,
                                  std::uint64_t seed) {
  checkSpec(spec);
  if (!ground_z_m)
    throw std::invalid_argument("generatePlants: ground_z_m must be a callable height function");
  const Leaflet leaflet = loadLeaflet(spec.leaflet_mesh);
  std::vector<Plant> plants;
  addCrop(spec, leaflet, ground_z_m, seed, plants);
  addWeeds(spec, leaflet, ground_z_m, seed, plants);
  return plants;
}

}  // namespace rowsim::field
