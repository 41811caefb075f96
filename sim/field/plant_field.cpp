#include "sim/field/plant_field.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>

#include "sim/core/input_error.hpp"
#include "sim/field/plant_mesh.hpp"
#include "sim/field/plant_shapes.hpp"
#include "sim/field/random_draws.hpp"
#include "sim/field/soybean_plant.hpp"
#include "sim/field/spec_checks.hpp"
#include "sim/os/interrupt.hpp"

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
  requireThat(static_cast<std::size_t>(spec.stage) < kSoybeanStageNames.size(),
              "PlantFieldSpec.stage", "one of SoybeanStage", static_cast<double>(spec.stage));
  requireFraction("PlantFieldSpec.stage_spread", spec.stage_spread);
  requireNonNegative("PlantFieldSpec.leaf_scatter_share", spec.leaf_scatter_share);
  requireNonNegative("PlantFieldSpec.weeds_per_m2", spec.weeds_per_m2);
  requireThat(
      spec.weeds_per_m2 * (spec.x_end_m - spec.x_begin_m) * weedStripWidth_m(spec) <= kMaxPlants,
      "PlantFieldSpec.weeds_per_m2", "low enough for at most 1e6 weeds expected",
      spec.weeds_per_m2);
  requirePositive("PlantFieldSpec.weed_height_m", spec.weed_height_m);
  requirePositive("PlantFieldSpec.weed_width_m", spec.weed_width_m);
  requireNonNegative("PlantFieldSpec.weed_row_clearance_m", spec.weed_row_clearance_m);
  requireThat(static_cast<double>(spec.surveyed.size()) <= kMaxPlants, "PlantFieldSpec.surveyed",
              "at most 1e6 plants", static_cast<double>(spec.surveyed.size()));
  for (std::size_t i = 0; i < spec.surveyed.size(); ++i) {
    const SurveyedPlant& plant = spec.surveyed[i];
    const std::string name = "PlantFieldSpec.surveyed[" + std::to_string(i) + "]";
    requireFinite(name + ".y_m", plant.y_m);
    requireThat(std::isfinite(plant.x_m) && (i == 0 || plant.x_m >= spec.surveyed[i - 1].x_m),
                name + ".x_m", "finite and ordered along x", plant.x_m);
    requireNonNegative(name + ".height_m", plant.height_m);
    requireNonNegative(name + ".leaf_width_m", plant.leaf_width_m);
    if (plant.trifoliates) {
      requireThat(*plant.trifoliates >= 0 && *plant.trifoliates <= kMaxUnfoldedTrifoliates,
                  name + ".trifoliates", "within [0, kMaxUnfoldedTrifoliates]",
                  static_cast<double>(*plant.trifoliates));
    }
  }
}

Plant placePlant(const PlantShape& shape, const geometry::TriangleMesh& leaflet_L,
                 double leaflet_length_m, const Eigen::Vector2d& foot_xy_W,
                 const std::function<double(double, double)>& ground_z_m) {
  Plant plant;
  plant.base_W =
      Eigen::Vector3d(foot_xy_W.x(), foot_xy_W.y(), ground_z_m(foot_xy_W.x(), foot_xy_W.y()));
  plant.mesh_W = buildPlantMesh(shape, leaflet_L, leaflet_length_m);
  for (Eigen::Vector3d& p : plant.mesh_W.vertices_m)
    p += plant.base_W;  // frame P is the world's, moved to the foot
  return plant;
}

// The first slot at or after x_m, in [0, slots]: slot k lies at x_begin +
// k * spacing, computed so everywhere, so neighbouring stretches never
// share a slot nor miss one.
long firstSlotFrom(const PlantFieldSpec& spec, double x_m) {
  const auto slots = static_cast<long>(slotsPerRow(spec));
  if (!(x_m > spec.x_begin_m)) return 0;
  if (!(x_m <= spec.x_begin_m + (slots - 1) * spec.spacing_m)) return slots;
  long slot = static_cast<long>(std::floor((x_m - spec.x_begin_m) / spec.spacing_m));
  while (spec.x_begin_m + slot * spec.spacing_m < x_m) ++slot;
  while (slot > 0 && spec.x_begin_m + (slot - 1) * spec.spacing_m >= x_m) --slot;
  return slot;
}

}  // namespace

PlantGenerator::PlantGenerator(const PlantFieldSpec& spec, std::uint64_t seed)
    : spec_(spec), seed_(seed) {
  checkSpec(spec_);
  leaflet_L_ = geometry::loadTriangleMesh(spec_.leaflet_mesh);
  leaflet_length_m_ = geometry::bounds(leaflet_L_).max().x();
  if (!(leaflet_length_m_ > 0.0)) {
    throw InputError(spec_.leaflet_mesh,
                     "a leaflet template must extend along +x from its petiole at the origin");
  }
}

std::vector<Plant> PlantGenerator::plantsIn(
    double x_begin_m, double x_end_m,
    const std::function<double(double x_m, double y_m)>& ground_z_m) const {
  if (!ground_z_m)
    throw std::invalid_argument("PlantGenerator: ground_z_m must be a callable height function");
  std::vector<Plant> plants;
  const PlantFieldSpec& spec = spec_;

  const std::uint64_t crop_seed = substreamSeed(seed_, kCropStream);
  if (!spec.surveyed.empty()) {
    surveyedPlantsIn(x_begin_m, x_end_m, ground_z_m, crop_seed, plants);
  }
  // Crops: each slot's draws come from a stream of its own (row, slot).
  const long first_slot = firstSlotFrom(spec, x_begin_m);
  const long end_slot = firstSlotFrom(spec, x_end_m);
  for (std::size_t row = 0; row < spec.row_offsets_m.size() && spec.surveyed.empty(); ++row) {
    const double row_offset_m = spec.row_offsets_m[row];
    const std::uint64_t row_seed = substreamSeed(crop_seed, row);
    for (long slot = first_slot; slot < end_slot; ++slot) {
      throwIfInterrupted();  // a field of many plants takes seconds: SIGINT must not wait
      std::mt19937_64 rng(substreamSeed(row_seed, static_cast<std::uint64_t>(slot)));
      StandardNormal normal;
      if (uniform01(rng) < spec.gap_probability) continue;
      const double x_m =
          spec.x_begin_m + slot * spec.spacing_m + spec.scatter_along_m * normal(rng);
      const double offset_m = row_offset_m + spec.scatter_across_m * normal(rng);
      const double size = meanOneLogNormal(rng, normal, spec.size_variation);
      const int trifoliates = drawUnfoldedTrifoliates(spec.stage, spec.stage_spread, rng);
      const PlantShape shape =
          sampleSoybeanShape(trifoliates, spec.height_m * size, spec.leaf_width_m * size,
                             leaflet_L_, leaflet_length_m_, spec.leaf_scatter_share, rng, normal);
      plants.push_back(placePlant(shape, leaflet_L_, leaflet_length_m_,
                                  pointBesideLine(spec.line, x_m, offset_m), ground_z_m));
      plants.back().row_offset_m = row_offset_m;
    }
  }

  // Weeds: a Poisson process over the strip between the outermost rows,
  // drawn cell by cell (each cell's gaps from a stream of its own), thinned
  // by the row bands: a Poisson process of the same density on what remains.
  const double strip_width_m = weedStripWidth_m(spec);
  if (strip_width_m == 0.0 || spec.weeds_per_m2 == 0.0) return plants;
  const double lowest_offset_m =
      *std::min_element(spec.row_offsets_m.begin(), spec.row_offsets_m.end());
  const auto onARow = [&spec](double offset_m) {
    return std::any_of(spec.row_offsets_m.begin(), spec.row_offsets_m.end(), [&](double row_m) {
      return std::abs(offset_m - row_m) < spec.weed_row_clearance_m;
    });
  };
  const std::uint64_t weed_seed = substreamSeed(seed_, kWeedStream);
  const double rate_per_m = spec.weeds_per_m2 * strip_width_m;
  const double from_m = std::max(x_begin_m, spec.x_begin_m);
  const double to_m = std::min(x_end_m, spec.x_end_m);
  if (from_m > to_m) return plants;
  const long first_cell = static_cast<long>(std::floor((from_m - spec.x_begin_m) / kWeedCell_m));
  const long last_cell = static_cast<long>(std::floor((to_m - spec.x_begin_m) / kWeedCell_m));
  for (long cell = std::max(first_cell, 0L); cell <= last_cell; ++cell) {
    throwIfInterrupted();
    std::mt19937_64 rng(substreamSeed(weed_seed, static_cast<std::uint64_t>(cell)));
    StandardNormal normal;
    const double cell_end_m = spec.x_begin_m + (cell + 1) * kWeedCell_m;
    for (double x_m = spec.x_begin_m + cell * kWeedCell_m;;) {
      x_m += -std::log(1.0 - uniform01(rng)) / rate_per_m;  // exponential gap along the line
      if (x_m >= cell_end_m || x_m > spec.x_end_m) break;
      const double offset_m = lowest_offset_m + strip_width_m * uniform01(rng);
      if (onARow(offset_m)) continue;
      const PlantShape shape =
          sampleWeedShape(spec.weed_height_m, spec.weed_width_m, spec.size_variation, rng, normal);
      if (x_m < x_begin_m || x_m >= x_end_m) continue;  // another stretch's weed
      plants.push_back(placePlant(shape, leaflet_L_, leaflet_length_m_,
                                  pointBesideLine(spec.line, x_m, offset_m), ground_z_m));
      plants.back().weed = true;
      plants.back().row_offset_m = offset_m;
    }
  }
  return plants;
}

void PlantGenerator::surveyedPlantsIn(double x_begin_m, double x_end_m,
                                      const std::function<double(double, double)>& ground_z_m,
                                      std::uint64_t crop_seed, std::vector<Plant>& plants) const {
  const std::vector<SurveyedPlant>& surveyed = spec_.surveyed;
  const auto first =
      std::lower_bound(surveyed.begin(), surveyed.end(), x_begin_m,
                       [](const SurveyedPlant& plant, double x_m) { return plant.x_m < x_m; });
  for (auto it = first; it != surveyed.end() && it->x_m < x_end_m; ++it) {
    throwIfInterrupted();
    const auto index = static_cast<std::uint64_t>(it - surveyed.begin());
    std::mt19937_64 rng(substreamSeed(crop_seed, index));
    StandardNormal normal;
    const bool measured = it->height_m > 0.0 || it->leaf_width_m > 0.0;
    const double size = meanOneLogNormal(rng, normal, measured ? 0.0 : spec_.size_variation);
    const int trifoliates = it->trifoliates
                                ? *it->trifoliates
                                : drawUnfoldedTrifoliates(spec_.stage, spec_.stage_spread, rng);
    const PlantShape shape =
        sampleSoybeanShape(trifoliates, size * (it->height_m > 0.0 ? it->height_m : spec_.height_m),
                           size * (it->leaf_width_m > 0.0 ? it->leaf_width_m : spec_.leaf_width_m),
                           leaflet_L_, leaflet_length_m_, spec_.leaf_scatter_share, rng, normal);
    plants.push_back(placePlant(shape, leaflet_L_, leaflet_length_m_,
                                Eigen::Vector2d(it->x_m, it->y_m), ground_z_m));
    // The row it stands in: the nearest of the spec's rows to its offset.
    const double offset_m = it->y_m - spec_.line.y_m(it->x_m);
    double row_m = offset_m;
    double nearest = std::numeric_limits<double>::infinity();
    for (const double row_offset_m : spec_.row_offsets_m) {
      if (std::abs(offset_m - row_offset_m) < nearest) {
        nearest = std::abs(offset_m - row_offset_m);
        row_m = row_offset_m;
      }
    }
    plants.back().row_offset_m = row_m;
  }
}

std::vector<Plant> generatePlants(const PlantFieldSpec& spec,
                                  const std::function<double(double x_m, double y_m)>& ground_z_m,
                                  std::uint64_t seed) {
  const PlantGenerator generator(spec, seed);
  return generator.plantsIn(-std::numeric_limits<double>::infinity(),
                            std::numeric_limits<double>::infinity(), ground_z_m);
}

}  // namespace rowsim::field
