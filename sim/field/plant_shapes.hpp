#pragma once
// Random shapes of the plants in the field: young soybean plants and small
// weeds. Every number drawn comes from the caller's generator, in a fixed
// order, so a seed fixes every plant.

#include <random>

#include "sim/field/plant_mesh.hpp"
#include "sim/field/random_draws.hpp"

namespace rowsim::field {

// A young soybean plant (VC to V1 stage): a 3 mm stem carrying the two
// opposite unifoliate leaves on short petioles, and in 70 % of plants the
// first trifoliate leaf emerging between them, steep and small. The plant's
// size is height_m and canopy_width_m times one log-normal factor of mean 1
// and relative spread size_variation; the unifoliates reach canopy_width / 2
// from the stem each (5 % spread), so tip to tip the canopy seen from above
// is about canopy_width wide, and the top is at the scaled height.
// Orientation: the leaf pair points in a uniformly random direction (young
// soybean leaves have no preferred direction relative to the row), each
// leaf 10 deg off opposite, pitched up 15 +- 8 deg (within 0-40 deg), its
// blade rolled +- 10 deg.
PlantShape sampleSoybeanShape(double height_m, double canopy_width_m, double size_variation,
                              std::mt19937_64& rng, StandardNormal& normal);

// A weed seedling: a 1.5 mm stem with two opposite leaflets (cotyledon-like,
// 20 deg off opposite), pitched up 25 +- 10 deg (within 0-50 deg), reaching
// width_m / 2 each from the stem, the top at height_m; size varied as above.
PlantShape sampleWeedShape(double height_m, double width_m, double size_variation,
                           std::mt19937_64& rng, StandardNormal& normal);

}  // namespace rowsim::field
