#pragma once
// Young soybean plants by vegetative growth stage (soybean_stage.hpp):
// cotyledons, the two opposite unifoliate leaves at the first node, and
// trifoliate leaves alternating at the nodes above, each a petiole carrying
// three leaflets, the terminal one on a petiolule. models/plants/README.md
// and docs/models.md give each figure's reason.

#include <random>

#include "sim/field/plant_mesh.hpp"
#include "sim/field/random_draws.hpp"
#include "sim/field/soybean_stage.hpp"
#include "sim/geometry/triangle_mesh.hpp"

namespace rowsim::field {

// The development of one plant of a field at `stage`: emergence and early
// growth vary by a few days from plant to plant, a leaf's interval, so a
// share `stage_spread` [1, within [0, 1]] of the plants is one stage behind
// or ahead (half each; a VE field's plants cannot be behind). Returns the
// plant's unfolded trifoliates (-1 for VE).
int drawUnfoldedTrifoliates(SoybeanStage stage, double stage_spread, std::mt19937_64& rng);

// A soybean plant with `trifoliates` unfolded trifoliate leaves (-1: VE; at
// most kMaxUnfoldedTrifoliates), the next one emerging above them. Its
// highest leaf point is at height_m [m, > 0] above the foot and its canopy,
// seen from above, spans canopy_span_m [m, > 0] tip to tip (canopySpan_m
// with this leaflet template); the stage, with per-leaf draws of size and
// angle, gives the structure within that size. leaf_scatter_share [1, >= 0]
// scales those draws' spreads: 1 a field-grown seedling's, 0 none (the
// nominal plant of the stage; the draws are still made, so a plant's other
// draws do not move with it). Throws std::invalid_argument for a count out
// of range.
PlantShape sampleSoybeanShape(int trifoliates, double height_m, double canopy_span_m,
                              const geometry::TriangleMesh& leaflet_L, double leaflet_length_m,
                              double leaf_scatter_share, std::mt19937_64& rng,
                              StandardNormal& normal);

}  // namespace rowsim::field
