#include "sim/field/soybean_plant.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "sim/core/units.hpp"

namespace rowsim::field {
namespace {

// The figures below are a soybean plant's proportions by stage, from the
// class descriptions of soybean development (models/plants/README.md gives
// the sources). They are nominal sizes of a plant grown into its stage
// [m]; sampleSoybeanShape then scales the leaves to the canopy span and the
// stem to the height, so only their ratios reach the field.
constexpr double kStemWidth_m = 0.003;  // main stem of a seedling, 2-4 mm

// Cotyledons: oval, about 15 mm long once open, sessile at the cotyledonary
// node, across the unifoliate pair (the two pairs are decussate); shed
// (yellowed, dropped) by V2.
constexpr double kCotyledonLength_m = 0.015;
constexpr int kCotyledonsShedAt = 2;                              // unfolded trifoliates
constexpr double kCotyledonPitchOpen_rad = 10.0 * kRadPerDeg;     // held out flat once open
constexpr double kCotyledonPitchOpening_rad = 35.0 * kRadPerDeg;  // VE: still opening

// Unifoliates: simple ovate blades about 50 mm long on 15 mm petioles when
// full grown, opposite at the first node above the cotyledons.
constexpr double kUnifoliateLength_m = 0.050;
constexpr double kUnifoliatePetiole_m = 0.015;
constexpr double kUnifoliateFoldedSize = 0.35;    // VE: still folded, a third of full size
constexpr double kUnifoliateUnrolledSize = 0.80;  // VC: just unrolled, still expanding
constexpr double kUnifoliateFoldedPitch_rad = 60.0 * kRadPerDeg;  // VE: folded, held up
constexpr double kUnifoliateYoungPitch_rad = 25.0 * kRadPerDeg;   // VC: newly unrolled
constexpr double kUnifoliatePitch_rad = 15.0 * kRadPerDeg;        // V1 on: spread out flat

// Trifoliates: node k (1 the first above the unifoliates) carries a petiole
// and three leaflets; the terminal leaflet on a petiolule of about a sixth
// of its length, the laterals nearly sessile, spread to either side, a
// little smaller. Leaflets and petioles grow longer up the stem (lower
// nodes' leaflets 4-7 cm, petioles 3-6 cm; longer at mid-stem).
constexpr double kTerminalLength_m = 0.055;  // first trifoliate's terminal leaflet
constexpr double kTerminalGrowthPerNode = 0.15;
constexpr double kPetiole_m = 0.035;  // first trifoliate's petiole
constexpr double kPetioleGrowthPerNode = 0.35;
constexpr double kLateralSize = 0.85;        // lateral leaflet length over terminal's
constexpr double kTerminalPetiolule = 0.15;  // terminal petiolule over its leaflet's length
constexpr double kLateralPetiolule = 0.04;   // lateral petiolules over their leaflets' length
constexpr double kLateralSpread_rad = 70.0 * kRadPerDeg;  // laterals off the petiole's direction
constexpr double kFoldedLateralSpread_rad = 15.0 * kRadPerDeg;  // emerging: folded together

// A leaf keeps expanding for about two leaf intervals after it unfolds: its
// size as a share of full grown by age (0: the newest unfolded), and the
// emerging one above it.
constexpr double kEmergingSize = 0.25;
constexpr double kSizeByAge[] = {0.55, 0.85, 1.0};
// Young leaves stand steeper: the emerging leaf's petiole and folded
// blades, then petiole and blade pitch by age (0, 1, older).
constexpr double kEmergingPitch_rad = 70.0 * kRadPerDeg;
constexpr double kPetiolePitchByAge_rad[] = {55.0 * kRadPerDeg, 45.0 * kRadPerDeg,
                                             35.0 * kRadPerDeg};
constexpr double kBladePitchByAge_rad[] = {30.0 * kRadPerDeg, 10.0 * kRadPerDeg, 10.0 * kRadPerDeg};

// Stem: the hypocotyl lifts the cotyledons about 30 mm above the soil, the
// epicotyl puts the unifoliate node about 25 mm above them once elongated,
// and trifoliate internodes are about 20 mm when full grown, elongating as
// their leaf expands.
constexpr double kHypocotyl_m = 0.030;
constexpr double kEpicotyl_m = 0.025;
constexpr double kEpicotylShortAtVE = 0.2;  // VE: the epicotyl has barely started
constexpr double kEpicotylShortAtVC = 0.6;
constexpr double kInternode_m = 0.020;
constexpr double kEmergingInternode = 0.2;  // share of full length under the emerging leaf

// Scatter between the leaves of one plant: the usual spreads of
// field-grown seedlings, not measurements. LeafScatter scales them all by
// one share (1: a field's seedling; 0: the nominal plant of its stage, as a
// replica is made).
constexpr double kLeafSizeSpread = 0.10;     // per leaf (petiole and leaflets together)
constexpr double kLeafletSizeSpread = 0.05;  // per leaflet, on top
constexpr double kInternodeSpread = 0.15;    // per stem segment
constexpr double kPitchSd_rad = 8.0 * kRadPerDeg;
constexpr double kRollSd_rad = 10.0 * kRadPerDeg;
constexpr double kOppositeSd_rad = 10.0 * kRadPerDeg;   // of a pair, off exactly opposite
constexpr double kAlternateSd_rad = 20.0 * kRadPerDeg;  // of a trifoliate, off its place
constexpr double kLeafletAzimuthSd_rad = 10.0 * kRadPerDeg;
constexpr double kMinPitch_rad = -20.0 * kRadPerDeg;  // a blade may droop below the horizontal
constexpr double kMaxPitch_rad = 85.0 * kRadPerDeg;

// The per-leaf spreads of one plant, each the field seedling's times `share`.
struct LeafScatter {
  explicit LeafScatter(double share)
      : leaf_size(share * kLeafSizeSpread),
        leaflet_size(share * kLeafletSizeSpread),
        internode(share * kInternodeSpread),
        pitch_rad(share * kPitchSd_rad),
        roll_rad(share * kRollSd_rad),
        opposite_rad(share * kOppositeSd_rad),
        alternate_rad(share * kAlternateSd_rad),
        leaflet_azimuth_rad(share * kLeafletAzimuthSd_rad) {}
  double leaf_size, leaflet_size, internode;  // relative standard deviations [1]
  double pitch_rad, roll_rad, opposite_rad, alternate_rad, leaflet_azimuth_rad;  // SDs [rad]
};

double pitchAbout(double mean_rad, const LeafScatter& scatter, std::mt19937_64& rng,
                  StandardNormal& normal) {
  return std::clamp(mean_rad + scatter.pitch_rad * normal(rng), kMinPitch_rad, kMaxPitch_rad);
}

// A leaf of one blade, its petiole and blade along one direction.
LeafShape simpleLeaf(double azimuth_rad, double pitch_rad, double petiole_m, double length_m,
                     const LeafScatter& scatter, std::mt19937_64& rng, StandardNormal& normal) {
  LeafShape leaf;
  leaf.azimuth_rad = azimuth_rad;
  leaf.pitch_rad = pitch_rad;
  leaf.petiole_length_m = petiole_m;
  LeafletShape blade;
  blade.azimuth_rad = azimuth_rad;
  blade.pitch_rad = pitch_rad;
  blade.roll_rad = scatter.roll_rad * normal(rng);
  blade.length_m = length_m;
  leaf.leaflets.push_back(blade);
  return leaf;
}

// Trifoliate at node `node` (1 = first), `age` leaf intervals after it
// unfolded (-1: still emerging).
LeafShape trifoliate(int node, int age, double azimuth_rad, const LeafScatter& scatter,
                     std::mt19937_64& rng, StandardNormal& normal) {
  const bool emerging = age < 0;
  const double size = (emerging ? kEmergingSize : kSizeByAge[std::min(age, 2)]) *
                      meanOneLogNormal(rng, normal, scatter.leaf_size);
  LeafShape leaf;
  leaf.azimuth_rad = azimuth_rad;
  leaf.pitch_rad =
      pitchAbout(emerging ? kEmergingPitch_rad : kPetiolePitchByAge_rad[std::min(age, 2)], scatter,
                 rng, normal);
  leaf.petiole_length_m = size * kPetiole_m * (1.0 + kPetioleGrowthPerNode * (node - 1));
  const double terminal_m = size * kTerminalLength_m * (1.0 + kTerminalGrowthPerNode * (node - 1));
  const double blade_pitch_rad =
      emerging ? kEmergingPitch_rad : kBladePitchByAge_rad[std::min(age, 2)];
  const double spread_rad = emerging ? kFoldedLateralSpread_rad : kLateralSpread_rad;
  for (const double side : {0.0, 1.0, -1.0}) {  // terminal, left lateral, right lateral
    const bool terminal = side == 0.0;
    LeafletShape leaflet;
    leaflet.azimuth_rad =
        azimuth_rad + side * spread_rad + scatter.leaflet_azimuth_rad * normal(rng);
    leaflet.pitch_rad = pitchAbout(blade_pitch_rad, scatter, rng, normal);
    leaflet.roll_rad = scatter.roll_rad * normal(rng);
    leaflet.length_m = (terminal ? 1.0 : kLateralSize) * terminal_m *
                       meanOneLogNormal(rng, normal, scatter.leaflet_size);
    leaflet.petiolule_length_m =
        (terminal ? kTerminalPetiolule : kLateralPetiolule) * leaflet.length_m;
    leaf.leaflets.push_back(leaflet);
  }
  return leaf;
}

}  // namespace

int drawUnfoldedTrifoliates(SoybeanStage stage, double stage_spread, std::mt19937_64& rng) {
  const double u = uniform01(rng);
  const int at_stage = unfoldedTrifoliates(stage);
  if (u < 0.5 * stage_spread) return std::max(at_stage - 1, unfoldedTrifoliates(SoybeanStage::kVE));
  if (u < stage_spread) return at_stage + 1;
  return at_stage;
}

PlantShape sampleSoybeanShape(int trifoliates, double height_m, double canopy_span_m,
                              const geometry::TriangleMesh& leaflet_L, double leaflet_length_m,
                              double leaf_scatter_share, std::mt19937_64& rng,
                              StandardNormal& normal) {
  if (trifoliates < -1 || trifoliates > kMaxUnfoldedTrifoliates) {
    throw std::invalid_argument("sampleSoybeanShape: unfolded trifoliates " +
                                std::to_string(trifoliates) + " outside [-1, " +
                                std::to_string(kMaxUnfoldedTrifoliates) + "]");
  }
  const bool ve = trifoliates < 0;
  const LeafScatter scatter(leaf_scatter_share);
  const double pair_azimuth_rad = 2.0 * kPi * uniform01(rng);
  PlantShape shape;
  shape.height_m = height_m;
  shape.stem_width_m = kStemWidth_m;

  // Node heights, nominal [m], one per leaf; made fractions of the top node's at the end.
  std::vector<double> node_heights_m;
  const double cotyledon_node_m = kHypocotyl_m * meanOneLogNormal(rng, normal, scatter.internode);
  const double epicotyl_share = ve                 ? kEpicotylShortAtVE
                                : trifoliates == 0 ? kEpicotylShortAtVC
                                                   : 1.0;
  const double unifoliate_node_m =
      cotyledon_node_m +
      epicotyl_share * kEpicotyl_m * meanOneLogNormal(rng, normal, scatter.internode);

  if (trifoliates < kCotyledonsShedAt) {
    const double pitch_rad = ve ? kCotyledonPitchOpening_rad : kCotyledonPitchOpen_rad;
    for (const double side : {-1.0, 1.0}) {
      // One draw per statement: the order of a call's arguments is the compiler's.
      const double azimuth_rad =
          pair_azimuth_rad + side * 0.5 * kPi + scatter.opposite_rad * normal(rng);
      const double leaf_pitch_rad = pitchAbout(pitch_rad, scatter, rng, normal);
      const double length_m = kCotyledonLength_m * meanOneLogNormal(rng, normal, scatter.leaf_size);
      node_heights_m.push_back(cotyledon_node_m);
      shape.leaves.push_back(
          simpleLeaf(azimuth_rad, leaf_pitch_rad, 0.0, length_m, scatter, rng, normal));
    }
  }
  const double unifoliate_size = ve                 ? kUnifoliateFoldedSize
                                 : trifoliates == 0 ? kUnifoliateUnrolledSize
                                                    : 1.0;
  const double unifoliate_pitch_rad = ve                 ? kUnifoliateFoldedPitch_rad
                                      : trifoliates == 0 ? kUnifoliateYoungPitch_rad
                                                         : kUnifoliatePitch_rad;
  for (int side = 0; side < 2; ++side) {
    const double size = unifoliate_size * meanOneLogNormal(rng, normal, scatter.leaf_size);
    const double azimuth_rad = pair_azimuth_rad + side * kPi + scatter.opposite_rad * normal(rng);
    const double pitch_rad = pitchAbout(unifoliate_pitch_rad, scatter, rng, normal);
    node_heights_m.push_back(unifoliate_node_m);
    shape.leaves.push_back(simpleLeaf(azimuth_rad, pitch_rad, size * kUnifoliatePetiole_m,
                                      size * kUnifoliateLength_m, scatter, rng, normal));
  }

  // The unfolded trifoliates and the one emerging above them (none at VE):
  // the first across the unifoliate pair, on either side, each next one
  // about half a turn from the one below (alternate).
  double node_m = unifoliate_node_m;
  const double first_side = uniform01(rng) < 0.5 ? -0.5 : 0.5;
  double azimuth_rad = pair_azimuth_rad + first_side * kPi + scatter.alternate_rad * normal(rng);
  for (int node = 1; !ve && node <= trifoliates + 1; ++node) {
    const int age = trifoliates - node;  // -1: emerging
    const double internode_share = age < 0 ? kEmergingInternode : kSizeByAge[std::min(age, 2)];
    node_m += internode_share * kInternode_m * meanOneLogNormal(rng, normal, scatter.internode);
    node_heights_m.push_back(node_m);
    shape.leaves.push_back(trifoliate(node, age, azimuth_rad, scatter, rng, normal));
    azimuth_rad += kPi + scatter.alternate_rad * normal(rng);
  }

  for (std::size_t i = 0; i < shape.leaves.size(); ++i)
    shape.leaves[i].node_fraction = node_heights_m[i] / node_m;  // node_m: the top node
  scaleLeaves(shape, canopy_span_m / canopySpan_m(shape, leaflet_L, leaflet_length_m));
  return shape;
}

}  // namespace rowsim::field
