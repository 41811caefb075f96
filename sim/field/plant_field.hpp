#pragma once
// Soybean rows and weeds as triangle meshes in the world frame, for the
// laser's ray casts and the renderer.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <vector>

#include "sim/field/soybean_stage.hpp"
#include "sim/field/target_line.hpp"
#include "sim/geometry/triangle_mesh.hpp"

namespace rowsim::field {

// A crop plant surveyed in a real field (field.plants_csv).
struct SurveyedPlant {
  double x_m = 0.0;           // foot of the stem [m, world x]
  double y_m = 0.0;           // foot of the stem [m, world y]
  double height_m = 0.0;      // measured height [m]; 0: drawn as a generated plant's
  double leaf_width_m = 0.0;  // measured canopy width [m]; 0: drawn as a generated plant's
  // Counted unfolded trifoliate leaves [1, within [0, kMaxUnfoldedTrifoliates]];
  // none: drawn as a generated plant's stage.
  std::optional<int> trifoliates;
};

struct PlantFieldSpec {
  // Rows, sown parallel to the target line as a seeder leaves them.
  TargetLine line;
  std::vector<double> row_offsets_m = {-0.6, 0.0,
                                       0.6};  // row centres, perpendicular to the line [m, +left]

  // Plant positions: slots every spacing_m from x_begin_m up to x_end_m
  // (line abscissa), each plant scattered about its slot.
  double x_begin_m = 0.0;          // first slot [m, world x]
  double x_end_m = 0.0;            // last slot at or before this [m, world x, > x_begin_m]
  double spacing_m = 0.10;         // distance between slots along the row [m, > 0]
  double scatter_along_m = 0.02;   // standard deviation along the row [m, >= 0]
  double scatter_across_m = 0.01;  // standard deviation across the row [m, >= 0]
  double gap_probability = 0.05;   // chance that a slot stays empty [1, within [0, 1]]

  // Soybean plants (soybean_plant.hpp): each plant's top lies height_m
  // and its canopy spans leaf_width_m (canopySpan_m), both times one
  // log-normal size factor of the plant; its growth stage gives the
  // structure within that size.
  double height_m = 0.060;      // mean height of the top above the ground [m, > 0]
  double leaf_width_m = 0.100;  // mean canopy width, leaf tip to leaf tip, seen from above [m, > 0]
  double size_variation =
      0.15;  // relative standard deviation of a plant's size (height and width together) [1, >= 0]
  SoybeanStage stage = SoybeanStage::kV1;  // the field's vegetative stage
  double stage_spread =
      0.4;  // share of plants a stage behind or ahead of it, half each [1, within [0, 1]]
  // The leaves' own scatter of size and angle within a plant, as a share of
  // a field-grown seedling's (sampleSoybeanShape) [1, >= 0]: 1 in a field,
  // 0 for a replica made as the nominal plant of its stage.
  double leaf_scatter_share = 1.0;

  // Weeds, scattered uniformly over the strip between the outermost rows
  // (none with a single row) except within weed_row_clearance_m of any row
  // centre.
  double weeds_per_m2 = 0.0;           // density on the strip outside the row bands [1/m^2, >= 0]
  double weed_height_m = 0.04;         // mean weed height [m, > 0]
  double weed_width_m = 0.03;          // mean weed span [m, > 0]
  double weed_row_clearance_m = 0.10;  // half width of the weed-free band on each row [m, >= 0]

  // Crop plants surveyed in the field, along x; when any, they replace the
  // slots above (the weeds stay as specified). Each plant's shape is drawn
  // from a stream of its index; a measured height or width is taken as it
  // is (no size variation), a missing one drawn as a generated plant's; a
  // counted stage likewise (no stage spread).
  std::vector<SurveyedPlant> surveyed;

  // Template leaflet (models/plants/soybean_leaflet.obj), read with loadTriangleMesh.
  std::filesystem::path leaflet_mesh;
};

struct Plant {
  Eigen::Vector3d base_W = Eigen::Vector3d::Zero();  // foot of the stem on the ground [m, world]
  geometry::TriangleMesh mesh_W;                     // the whole plant [m, world]
  bool weed = false;
  // A crop plant: its row's nominal offset from the target line [m, +left].
  // A weed: its own offset from the target line [m, +left].
  double row_offset_m = 0.0;
};

// Generates the spec's plants for any stretch of the row, so that a long
// field can be planted tile by tile as the tractor advances. Every plant is
// a function of the seed and its own place alone: a crop plant of its row's
// index and its slot's number, a weed of the 1 m cell of line abscissa it
// falls in (kWeedCell_m). So the plants of [a, b) and [b, c) together are
// exactly the plants of [a, c), bit for bit, whatever the stretches.
//
// A crop plant stands at its slot's abscissa plus its along-row scatter,
// and at its row offset plus its across-row scatter, both measured along
// and perpendicular to the (possibly meandering) line; its foot is at
// ground_z_m(x, y) [m, world z]. Weeds form a Poisson process of the given
// density in (line abscissa, offset) coordinates (for a straight line,
// plain area density). Crops and weeds draw from separate random streams
// of `seed`, so adding weeds leaves the crop unchanged.
class PlantGenerator {
 public:
  // Throws std::invalid_argument naming the field ("PlantFieldSpec.spacing_m")
  // for a spec out of range, and rowsim::InputError naming the file if the
  // leaflet mesh cannot be read or does not extend along +x.
  PlantGenerator(const PlantFieldSpec& spec, std::uint64_t seed);

  // The crop plants whose slot lies in [x_begin_m, x_end_m) (line abscissa,
  // world x), row by row in the order of row_offsets_m, each along x (or the
  // surveyed plants whose foot lies there, in their order); then the weeds
  // whose abscissa lies there, along x. Throws
  // std::invalid_argument for an empty ground_z_m.
  std::vector<Plant> plantsIn(
      double x_begin_m, double x_end_m,
      const std::function<double(double x_m, double y_m)>& ground_z_m) const;

  const PlantFieldSpec& spec() const { return spec_; }

 private:
  // Appends the surveyed plants whose foot lies in [x_begin_m, x_end_m).
  void surveyedPlantsIn(double x_begin_m, double x_end_m,
                        const std::function<double(double, double)>& ground_z_m,
                        std::uint64_t crop_seed, std::vector<Plant>& plants) const;

  PlantFieldSpec spec_;
  std::uint64_t seed_;
  geometry::TriangleMesh leaflet_L_;  // the template leaflet [m, frame L]
  double leaflet_length_m_ = 0.0;     // its length along +x from the petiole [m]
};

// Weeds are drawn cell by cell over this much line abscissa [m].
inline constexpr double kWeedCell_m = 1.0;

// All the spec's plants at once: PlantGenerator(spec, seed).plantsIn over
// the whole row.
std::vector<Plant> generatePlants(const PlantFieldSpec& spec,
                                  const std::function<double(double x_m, double y_m)>& ground_z_m,
                                  std::uint64_t seed);

}  // namespace rowsim::field
