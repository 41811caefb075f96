#include "sim/field/soybean_plant.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "sim/core/units.hpp"

namespace rowsim::field {
namespace {

const std::filesystem::path kLeafletFile =
    std::filesystem::path(ROWSIM_MODELS_DIR) / "plants/soybean_leaflet.obj";

constexpr double kHeight_m = 0.060;     // the thesis's plants: about 60 mm tall,
constexpr double kSpan_m = 0.100;       // leaves about 100 mm across
constexpr int kPlants = 400;            // per stage: enough for the statistics below
constexpr double kFieldSeedling = 1.0;  // leaf scatter share: a field-grown seedling's

double wrapped_rad(double angle_rad) { return std::remainder(angle_rad, 2.0 * kPi); }

std::size_t leafletCount(const PlantShape& shape) {
  std::size_t n = 0;
  for (const LeafShape& leaf : shape.leaves) n += leaf.leaflets.size();
  return n;
}

class SoybeanPlantTest : public ::testing::Test {
 protected:
  const geometry::TriangleMesh leaflet_L_ = geometry::loadTriangleMesh(kLeafletFile);
  const double leaflet_length_m_ = geometry::bounds(leaflet_L_).max().x();

  PlantShape sample(int trifoliates, std::mt19937_64& rng, StandardNormal& normal) const {
    return sampleSoybeanShape(trifoliates, kHeight_m, kSpan_m, leaflet_L_, leaflet_length_m_,
                              kFieldSeedling, rng, normal);
  }
};

TEST_F(SoybeanPlantTest, StagesNameTheirUnfoldedTrifoliates) {
  EXPECT_EQ(unfoldedTrifoliates(SoybeanStage::kVE), -1);
  EXPECT_EQ(unfoldedTrifoliates(SoybeanStage::kVC), 0);
  EXPECT_EQ(unfoldedTrifoliates(SoybeanStage::kV1), 1);
  EXPECT_EQ(unfoldedTrifoliates(SoybeanStage::kV3), 3);
  EXPECT_EQ(kSoybeanStageNames.size(), static_cast<std::size_t>(SoybeanStage::kV3) + 1);
}

TEST_F(SoybeanPlantTest, LeavesAndLeafletsByStage) {
  std::mt19937_64 rng(1);
  StandardNormal normal;
  // Cotyledons (2 blades, up to V1), the unifoliate pair (2 blades), the
  // unfolded trifoliates and the one emerging above them (3 blades each;
  // none at VE).
  struct Expected {
    int trifoliates;
    std::size_t leaves, leaflets;
  };
  for (const Expected& e : {Expected{-1, 4, 4}, Expected{0, 5, 7}, Expected{1, 6, 10},
                            Expected{2, 5, 11}, Expected{3, 6, 14}, Expected{5, 8, 20}}) {
    const PlantShape shape = sample(e.trifoliates, rng, normal);
    EXPECT_EQ(shape.leaves.size(), e.leaves) << "trifoliates " << e.trifoliates;
    EXPECT_EQ(leafletCount(shape), e.leaflets) << "trifoliates " << e.trifoliates;
  }
  EXPECT_THROW(sample(-2, rng, normal), std::invalid_argument);
  EXPECT_THROW(sample(kMaxUnfoldedTrifoliates + 1, rng, normal), std::invalid_argument);
}

TEST_F(SoybeanPlantTest, TopAtTheHeightAndCanopyAtTheSpanAtEveryStage) {
  std::mt19937_64 rng(2);
  StandardNormal normal;
  for (int trifoliates = 0; trifoliates <= kMaxUnfoldedTrifoliates; ++trifoliates) {
    int exact_tops = 0;
    for (int i = 0; i < kPlants; ++i) {
      const PlantShape shape = sample(trifoliates, rng, normal);
      // Exact by construction, up to rounding of millimetre-sized sums.
      EXPECT_NEAR(canopySpan_m(shape, leaflet_L_, leaflet_length_m_), kSpan_m, 1e-12);
      const double top_m =
          geometry::bounds(buildPlantMesh(shape, leaflet_L_, leaflet_length_m_)).max().z();
      // The top lands at the height unless a steep leaf low on the stem
      // rises so far that the top node would come below a quarter of the
      // height: under 1 % of plants this size at any stage, the top then
      // higher by 17 % at most in 7000 plants.
      exact_tops += std::abs(top_m - kHeight_m) < 1e-12 ? 1 : 0;
      EXPECT_GE(top_m, kHeight_m - 1e-12);
      EXPECT_LT(top_m, 1.25 * kHeight_m) << "trifoliates " << trifoliates;
    }
    EXPECT_GE(exact_tops, 0.97 * kPlants) << "trifoliates " << trifoliates;
  }
}

TEST_F(SoybeanPlantTest, AnEmergedSeedlingIsTallerThanItIsWide) {
  // VE: the folded unifoliates stand up at 60 deg; a span of 100 mm makes
  // them rise above 60 mm, so the top ends higher than asked for. A
  // seedling of its own proportions (60 mm tall, 40 mm across) is built as
  // asked but for the odd steep leaf (as above).
  std::mt19937_64 rng(8);
  StandardNormal normal;
  int exact_tops = 0;
  for (int i = 0; i < kPlants; ++i) {
    const PlantShape wide = sample(-1, rng, normal);
    EXPECT_GT(geometry::bounds(buildPlantMesh(wide, leaflet_L_, leaflet_length_m_)).max().z(),
              kHeight_m);
    const PlantShape own = sampleSoybeanShape(-1, kHeight_m, 0.040, leaflet_L_, leaflet_length_m_,
                                              kFieldSeedling, rng, normal);
    EXPECT_NEAR(canopySpan_m(own, leaflet_L_, leaflet_length_m_), 0.040, 1e-12);
    const double top_m =
        geometry::bounds(buildPlantMesh(own, leaflet_L_, leaflet_length_m_)).max().z();
    exact_tops += std::abs(top_m - kHeight_m) < 1e-12 ? 1 : 0;
  }
  EXPECT_GE(exact_tops, 0.97 * kPlants);
}

TEST_F(SoybeanPlantTest, NodesRiseUpTheStemAndTrifoliatesAlternate) {
  std::mt19937_64 rng(3);
  StandardNormal normal;
  double off_alternate_rad = 0.0, off_across_pair_rad = 0.0;
  int alternations = 0;
  for (int i = 0; i < kPlants; ++i) {
    const PlantShape shape = sample(3, rng, normal);  // V3: unifoliates, four trifoliate nodes
    ASSERT_EQ(shape.leaves.size(), 6u);
    const LeafShape& left = shape.leaves[0];
    const LeafShape& right = shape.leaves[1];
    EXPECT_EQ(left.node_fraction, right.node_fraction);  // opposite, at one node
    double below = left.node_fraction;
    for (std::size_t k = 2; k < shape.leaves.size(); ++k) {
      EXPECT_GT(shape.leaves[k].node_fraction, below);
      below = shape.leaves[k].node_fraction;
    }
    EXPECT_EQ(shape.leaves.back().node_fraction, 1.0);  // the emerging leaf at the top node
    off_across_pair_rad +=
        std::abs(std::abs(wrapped_rad(shape.leaves[2].azimuth_rad - left.azimuth_rad)) - 0.5 * kPi);
    for (std::size_t k = 3; k < shape.leaves.size(); ++k, ++alternations) {
      off_alternate_rad += std::abs(
          wrapped_rad(shape.leaves[k].azimuth_rad - shape.leaves[k - 1].azimuth_rad - kPi));
    }
  }
  // Each trifoliate lies 20 deg (sd) off half a turn from the one below:
  // the mean absolute deviation of a normal is 0.8 sd, 16 deg, estimated
  // over 1200 pairs to within 0.5 deg; 20 deg leaves room. The first one
  // is across the unifoliate pair with that 20 deg and the pair's own 10
  // deg scatter: about 18 deg; 25 deg leaves room.
  EXPECT_LT(off_alternate_rad / alternations, 20.0 * kRadPerDeg);
  EXPECT_LT(off_across_pair_rad / kPlants, 25.0 * kRadPerDeg);
}

TEST_F(SoybeanPlantTest, YoungerLeavesStandSteeper) {
  std::mt19937_64 rng(4);
  StandardNormal normal;
  double emerging_rad = 0.0, newest_rad = 0.0, oldest_rad = 0.0;
  for (int i = 0; i < kPlants; ++i) {
    const PlantShape shape = sample(3, rng, normal);
    oldest_rad += shape.leaves[2].pitch_rad;  // first trifoliate, unfolded three leaves ago
    newest_rad += shape.leaves[4].pitch_rad;  // third, the newest unfolded
    emerging_rad += shape.leaves[5].pitch_rad;
  }
  // Means of 400 draws of 8 deg sd differ by 0.4 deg at most by chance;
  // the model's means are 35, 55 and 70 deg.
  EXPECT_GT(emerging_rad, newest_rad + kPlants * 10.0 * kRadPerDeg);
  EXPECT_GT(newest_rad, oldest_rad + kPlants * 15.0 * kRadPerDeg);
}

TEST_F(SoybeanPlantTest, TrifoliatesCarryAStalkedTerminalAndTwoNearlySessileLaterals) {
  std::mt19937_64 rng(5);
  StandardNormal normal;
  const PlantShape shape = sample(2, rng, normal);
  for (std::size_t k = 2; k < shape.leaves.size(); ++k) {
    const std::vector<LeafletShape>& leaflets = shape.leaves[k].leaflets;
    ASSERT_EQ(leaflets.size(), 3u);
    EXPECT_GT(shape.leaves[k].petiole_length_m, 0.0);
    EXPECT_GT(leaflets[0].petiolule_length_m, 2.0 * leaflets[1].petiolule_length_m);
    EXPECT_GT(leaflets[0].petiolule_length_m, 2.0 * leaflets[2].petiolule_length_m);
  }
}

TEST_F(SoybeanPlantTest, SameDrawsSameShape) {
  std::mt19937_64 rng_a(6), rng_b(6);
  StandardNormal normal_a, normal_b;
  for (int trifoliates = -1; trifoliates <= 3; ++trifoliates) {
    const geometry::TriangleMesh a =
        buildPlantMesh(sample(trifoliates, rng_a, normal_a), leaflet_L_, leaflet_length_m_);
    const geometry::TriangleMesh b =
        buildPlantMesh(sample(trifoliates, rng_b, normal_b), leaflet_L_, leaflet_length_m_);
    EXPECT_EQ(a.vertices_m, b.vertices_m);
    EXPECT_EQ(a.triangles, b.triangles);
  }
}

TEST_F(SoybeanPlantTest, AReplicaWithoutLeafScatterIsTheNominalPlantOfItsStage) {
  // V1, leaf scatter 0: every leaf at its stage's nominal size and angle
  // (soybean_plant.cpp), by hand from the nominal figures: cotyledon node
  // 30 mm, unifoliate node 30 + 25 = 55 mm, the first trifoliate (age 0)
  // 0.55 x 20 = 11 mm above it, the emerging one 0.2 x 20 = 4 mm above that
  // (top node 70 mm); unifoliate blades 50 mm on 15 mm petioles; the first
  // trifoliate's terminal leaflet 0.55 x 55 mm, its laterals 0.85 of that.
  // All lengths are then scaled together to the span, so only ratios are
  // checked. 1e-12: rounding of millimetre-sized products.
  for (const std::uint64_t seed : {1u, 2u, 3u}) {
    std::mt19937_64 rng(seed);
    StandardNormal normal;
    const PlantShape shape =
        sampleSoybeanShape(1, kHeight_m, kSpan_m, leaflet_L_, leaflet_length_m_, 0.0, rng, normal);
    ASSERT_EQ(shape.leaves.size(), 6u);  // 2 cotyledons, 2 unifoliates, 2 trifoliates
    const LeafShape& left = shape.leaves[2];
    const LeafShape& right = shape.leaves[3];
    EXPECT_NEAR(std::abs(wrapped_rad(right.azimuth_rad - left.azimuth_rad)), kPi, 1e-12);
    for (const LeafShape* unifoliate : {&left, &right}) {
      EXPECT_NEAR(unifoliate->pitch_rad, 15.0 * kRadPerDeg, 1e-12);
      EXPECT_NEAR(unifoliate->leaflets[0].roll_rad, 0.0, 1e-12);
      EXPECT_NEAR(unifoliate->node_fraction, 55.0 / 70.0, 1e-12);
      EXPECT_NEAR(unifoliate->leaflets[0].length_m / unifoliate->petiole_length_m, 50.0 / 15.0,
                  1e-12);
    }
    EXPECT_NEAR(left.leaflets[0].length_m, right.leaflets[0].length_m, 1e-12);
    const LeafShape& first = shape.leaves[4];
    EXPECT_NEAR(first.node_fraction, 66.0 / 70.0, 1e-12);
    EXPECT_NEAR(std::abs(wrapped_rad(first.azimuth_rad - left.azimuth_rad)), 0.5 * kPi, 1e-12);
    EXPECT_NEAR(first.leaflets[0].length_m / left.leaflets[0].length_m, 0.55 * 55.0 / 50.0, 1e-12);
    EXPECT_NEAR(first.leaflets[1].length_m, 0.85 * first.leaflets[0].length_m, 1e-12);
    EXPECT_NEAR(first.leaflets[2].length_m, first.leaflets[1].length_m, 1e-12);
  }
}

TEST_F(SoybeanPlantTest, TheLeafScatterShareLeavesThePlantsOtherDrawsWhereTheyWere) {
  // The draws are made whatever the share, so what is drawn after a plant
  // (the next plant of a field) is the same with and without its scatter.
  std::mt19937_64 rng_nominal(5), rng_seedling(5);
  StandardNormal normal_nominal, normal_seedling;
  sampleSoybeanShape(2, kHeight_m, kSpan_m, leaflet_L_, leaflet_length_m_, 0.0, rng_nominal,
                     normal_nominal);
  sampleSoybeanShape(2, kHeight_m, kSpan_m, leaflet_L_, leaflet_length_m_, kFieldSeedling,
                     rng_seedling, normal_seedling);
  EXPECT_EQ(normal_nominal(rng_nominal), normal_seedling(rng_seedling));
  EXPECT_EQ(rng_nominal(), rng_seedling());
}

TEST(DrawUnfoldedTrifoliates, SpreadsAStageEitherSide) {
  std::mt19937_64 rng(7);
  constexpr int kDraws = 10000;
  int behind = 0, at = 0, ahead = 0;
  for (int i = 0; i < kDraws; ++i) {
    const int n = drawUnfoldedTrifoliates(SoybeanStage::kV2, 0.4, rng);
    behind += n == 1;
    at += n == 2;
    ahead += n == 3;
  }
  EXPECT_EQ(behind + at + ahead, kDraws);
  // Binomial counts: sd sqrt(10000 * 0.2 * 0.8) = 40; 5 sd.
  EXPECT_NEAR(behind, 2000, 200);
  EXPECT_NEAR(ahead, 2000, 200);
  for (int i = 0; i < 1000; ++i) {
    EXPECT_EQ(drawUnfoldedTrifoliates(SoybeanStage::kV1, 0.0, rng), 1);
    EXPECT_GE(drawUnfoldedTrifoliates(SoybeanStage::kVE, 1.0, rng), -1);
  }
}

}  // namespace
}  // namespace rowsim::field
