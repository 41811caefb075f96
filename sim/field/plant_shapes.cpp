#include "sim/field/plant_shapes.hpp"

#include <algorithm>
#include <cmath>

#include "sim/core/units.hpp"

namespace rowsim::field {
namespace {

// Soybean.
constexpr double kSoybeanStemWidth_m = 0.003;
constexpr double kUnifoliatePetioleFraction =
    0.15;  // share of a unifoliate's reach taken by its petiole
constexpr double kUnifoliateReachSpread =
    0.05;  // relative spread of one leaf's reach about the plant's
constexpr double kUnifoliatePitchMean_rad = 15.0 * kRadPerDeg;
constexpr double kUnifoliatePitchSd_rad = 8.0 * kRadPerDeg;
constexpr double kUnifoliatePitchMax_rad = 40.0 * kRadPerDeg;
// Deviation of the second leaf from exactly opposite.
constexpr double kOppositeSd_rad = 10.0 * kRadPerDeg;
constexpr double kRollSd_rad = 10.0 * kRadPerDeg;
constexpr double kTrifoliateProbability =
    0.7;  // share of plants already showing the first trifoliate
constexpr double kTrifoliateLengthFraction =
    0.45;  // its leaflet length, as a fraction of the unifoliate reach
constexpr double kTrifoliatePitchMean_rad = 50.0 * kRadPerDeg;
constexpr double kTrifoliatePitchSd_rad = 10.0 * kRadPerDeg;
constexpr double kTrifoliatePitchMin_rad = 20.0 * kRadPerDeg;
constexpr double kTrifoliatePitchMax_rad = 75.0 * kRadPerDeg;
constexpr double kTrifoliateAzimuthSd_rad = 20.0 * kRadPerDeg;

// Weed.
constexpr double kWeedStemWidth_m = 0.0015;
constexpr double kWeedOppositeSd_rad = 20.0 * kRadPerDeg;
constexpr double kWeedPitchMean_rad = 25.0 * kRadPerDeg;
constexpr double kWeedPitchSd_rad = 10.0 * kRadPerDeg;
constexpr double kWeedPitchMax_rad = 50.0 * kRadPerDeg;

double drawPitch(std::mt19937_64& rng, StandardNormal& normal, double mean_rad, double sd_rad,
                 double min_rad, double max_rad) {
  return std::clamp(mean_rad + sd_rad * normal(rng), min_rad, max_rad);
}

// A leaf whose tip lies `reach_m` from the stem axis horizontally, a
// fraction of that reach taken by the petiole.
LeafShape leafReaching(double reach_m, double petiole_fraction, double azimuth_rad,
                       double pitch_rad, double roll_rad) {
  const double along_pitch_m = reach_m / std::cos(pitch_rad);
  LeafShape leaf;
  leaf.azimuth_rad = azimuth_rad;
  leaf.pitch_rad = pitch_rad;
  leaf.roll_rad = roll_rad;
  leaf.petiole_length_m = petiole_fraction * along_pitch_m;
  leaf.length_m = (1.0 - petiole_fraction) * along_pitch_m;
  return leaf;
}

}  // namespace

PlantShape sampleSoybeanShape(double height_m, double canopy_width_m, double size_variation,
                              std::mt19937_64& rng, StandardNormal& normal) {
  const double size = meanOneLogNormal(rng, normal, size_variation);
  const double reach_m = 0.5 * canopy_width_m * size;
  const double pair_azimuth_rad = 2.0 * kPi * uniform01(rng);
  PlantShape shape;
  shape.height_m = height_m * size;
  shape.stem_width_m = kSoybeanStemWidth_m;
  for (int side = 0; side < 2; ++side) {
    const double leaf_reach_m = reach_m * meanOneLogNormal(rng, normal, kUnifoliateReachSpread);
    const double azimuth_rad = pair_azimuth_rad + side * kPi + kOppositeSd_rad * normal(rng);
    const double pitch_rad = drawPitch(rng, normal, kUnifoliatePitchMean_rad,
                                       kUnifoliatePitchSd_rad, 0.0, kUnifoliatePitchMax_rad);
    const double roll_rad = kRollSd_rad * normal(rng);
    shape.leaves.push_back(
        leafReaching(leaf_reach_m, kUnifoliatePetioleFraction, azimuth_rad, pitch_rad, roll_rad));
  }
  if (uniform01(rng) < kTrifoliateProbability) {
    // It comes out of the node between the unifoliates, on either side.
    const double side = uniform01(rng) < 0.5 ? -1.0 : 1.0;
    LeafShape leaf;
    leaf.azimuth_rad = pair_azimuth_rad + side * 0.5 * kPi + kTrifoliateAzimuthSd_rad * normal(rng);
    leaf.pitch_rad = drawPitch(rng, normal, kTrifoliatePitchMean_rad, kTrifoliatePitchSd_rad,
                               kTrifoliatePitchMin_rad, kTrifoliatePitchMax_rad);
    leaf.roll_rad = kRollSd_rad * normal(rng);
    leaf.length_m = kTrifoliateLengthFraction * reach_m;
    shape.leaves.push_back(leaf);
  }
  return shape;
}

PlantShape sampleWeedShape(double height_m, double width_m, double size_variation,
                           std::mt19937_64& rng, StandardNormal& normal) {
  const double size = meanOneLogNormal(rng, normal, size_variation);
  const double reach_m = 0.5 * width_m * size;
  const double pair_azimuth_rad = 2.0 * kPi * uniform01(rng);
  PlantShape shape;
  shape.height_m = height_m * size;
  shape.stem_width_m = kWeedStemWidth_m;
  for (int side = 0; side < 2; ++side) {
    const double azimuth_rad = pair_azimuth_rad + side * kPi + kWeedOppositeSd_rad * normal(rng);
    const double pitch_rad =
        drawPitch(rng, normal, kWeedPitchMean_rad, kWeedPitchSd_rad, 0.0, kWeedPitchMax_rad);
    const double roll_rad = kRollSd_rad * normal(rng);
    shape.leaves.push_back(leafReaching(reach_m, 0.0, azimuth_rad, pitch_rad, roll_rad));
  }
  return shape;
}

}  // namespace rowsim::field
