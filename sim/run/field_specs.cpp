#include "sim/run/field_specs.hpp"

#include <algorithm>
#include <memory>
#include <vector>

#include "sim/core/seeds.hpp"
#include "sim/core/units.hpp"
#include "sim/field/elevation_raster.hpp"
#include "sim/field/unevenness.hpp"
#include "sim/input/csv_table.hpp"
#include "sim/scenario/load.hpp"

namespace rowsim::run {
namespace {

// Plants stop this far short of the terrain's ends [m]: a plant's canopy and
// its scatter along the row stay on the terrain.
constexpr double kPlantEndMargin_m = 0.3;
// Tiles of the field generated at a time [m]: small against the scenery
// kept (kSceneryBehind_m behind, about 3 m ahead: field_scene.hpp), so
// little more is held than needed; any length gives the same field.
constexpr double kTileLength_m = 2.0;

// field.plants_csv's plants on the field (checked when the scenario was
// loaded), along x.
std::vector<field::SurveyedPlant> surveyedPlants(const scenario::Scenario& s) {
  const NamedColumns table =
      readNamedColumns(s.resolve(s.field.plants_csv), "surveyed plants",
                       scenario::kSurveyedPlantColumns, scenario::kSurveyedPlantOptionalColumns);
  std::vector<field::SurveyedPlant> plants;
  for (std::size_t i = 0; i < table.rows(); ++i) {
    field::SurveyedPlant plant;
    plant.x_m = table.columns.at("x_m")[i];
    plant.y_m = table.columns.at("y_m")[i];
    if (plant.x_m < 0.0 || plant.x_m > s.field.length_m) continue;
    if (table.has("height_mm")) plant.height_m = mmToM(table.columns.at("height_mm")[i]);
    if (table.has("leaf_width_mm")) {
      plant.leaf_width_m = mmToM(table.columns.at("leaf_width_mm")[i]);
    }
    if (table.has("trifoliates")) {
      plant.trifoliates = static_cast<int>(table.columns.at("trifoliates")[i]);
    }
    plants.push_back(plant);
  }
  std::stable_sort(
      plants.begin(), plants.end(),
      [](const field::SurveyedPlant& a, const field::SurveyedPlant& b) { return a.x_m < b.x_m; });
  return plants;
}

field::PlantFieldSpec plantSpec(const scenario::Scenario& s, const field::TargetLine& line) {
  field::PlantFieldSpec spec;
  spec.line = line;
  spec.row_offsets_m.clear();
  const int n = s.field.row_count;
  for (int i = 0; i < n; ++i) {
    spec.row_offsets_m.push_back(mmToM((i - (n - 1) / 2) * s.field.row_spacing_mm));
  }
  spec.x_begin_m = kPlantEndMargin_m;
  spec.x_end_m = s.field.length_m - kPlantEndMargin_m;
  spec.spacing_m = mmToM(s.field.plant_spacing_mm);
  spec.scatter_along_m = mmToM(s.field.plant_scatter_along_mm);
  spec.scatter_across_m = mmToM(s.field.plant_scatter_across_mm);
  spec.gap_probability = s.field.gap_probability;
  spec.height_m = mmToM(s.field.plant_height_mm);
  spec.leaf_width_m = mmToM(s.field.leaf_width_mm);
  spec.size_variation = s.field.plant_size_variation;
  spec.stage = s.field.plant_stage;
  spec.stage_spread = s.field.plant_stage_spread;
  spec.weeds_per_m2 = s.field.weeds_per_m2;
  spec.leaflet_mesh = s.resolve(s.field.leaflet_mesh);
  if (!s.field.plants_csv.empty()) spec.surveyed = surveyedPlants(s);
  return spec;
}

}  // namespace

FieldSpecs fieldSpecs(const scenario::Scenario& s) {
  FieldSpecs specs;
  const bool groove = s.field.target == scenario::FieldTarget::kGroove;
  specs.line.meander_amplitude_m = mmToM(s.field.meander_amplitude_mm);
  specs.line.meander_wavelength_m = s.field.meander_wavelength_m;
  if (!s.field.line_csv.empty()) {
    const InterpolationTable survey =
        readInterpolationTable(s.resolve(s.field.line_csv), "x_m, y_m");
    specs.line.surveyed = std::make_shared<field::CubicSpline>(survey.x, survey.y);
  }

  field::TerrainSpec& terrain = specs.terrain;
  terrain.x_min_m = 0;
  terrain.x_max_m = s.field.length_m;
  terrain.y_min_m = -0.5 * s.field.width_m;
  terrain.y_max_m = 0.5 * s.field.width_m;
  terrain.spacing_m = mmToM(s.field.grid_mm);
  terrain.roughness_rms_m = mmToM(s.field.roughness_rms_mm);
  terrain.roughness_correlation_m = mmToM(s.field.roughness_correlation_mm);
  terrain.groove = groove;
  terrain.groove_width_m = mmToM(s.field.groove_width_mm);
  terrain.groove_depth_m = mmToM(s.field.groove_depth_mm);
  terrain.groove_crumble_rms_m = mmToM(s.field.groove_crumble_mm);
  terrain.groove_crumble_correlation_m = mmToM(s.field.groove_crumble_correlation_mm);
  terrain.groove_shift_rms_m = mmToM(s.field.groove_shift_mm);
  terrain.groove_shift_correlation_m = s.field.groove_shift_correlation_m;
  terrain.groove_fill_rms_m = mmToM(s.field.groove_fill_mm);
  terrain.line = specs.line;
  if (!s.field.terrain.empty()) {
    // The model the scenario's check read (the same file, placement and field).
    terrain.measured = field::sharedElevationRaster(
        s.resolve(s.field.terrain), "field.terrain",
        {s.field.terrain_origin_x_m, s.field.terrain_origin_y_m, s.field.terrain_heading_deg},
        {terrain.x_min_m, terrain.x_max_m, terrain.y_min_m, terrain.y_max_m});
  }
  if (s.field.unevenness != field::UnevennessClass::kNone) {
    // Over the terrain's extent, from the run's own stream: tiles made in
    // any order interpolate one surface.
    field::UnevennessSpec unevenness;
    unevenness.psd_m3 = field::unevennessPsd_m3(s.field.unevenness);
    unevenness.x_min_m = terrain.x_min_m;
    unevenness.x_max_m = terrain.x_max_m;
    unevenness.y_min_m = terrain.y_min_m;
    unevenness.y_max_m = terrain.y_max_m;
    terrain.measured = std::make_shared<const field::ElevationModel>(
        field::generateUnevenness(unevenness, streamSeed(s.sim.seed, Stream::kUnevenness)));
  }
  if (!groove) specs.plants = plantSpec(s, specs.line);
  return specs;
}

field::TiledField tiledField(const scenario::Scenario& s, FieldSpecs specs) {
  return field::TiledField(specs.terrain, streamSeed(s.sim.seed, Stream::kTerrain), specs.plants,
                           streamSeed(s.sim.seed, Stream::kPlants), kTileLength_m);
}

}  // namespace rowsim::run
