// Tests of sim/world/tyre_footprint: the contact patch's size against the
// chord formula, and the support plane over it against grounds whose
// answer is known by hand: a tilted plane (reproduced exactly, whatever the
// heading) and a single clod (averaged away).

#include "sim/world/tyre_footprint.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <utility>

namespace rowsim::world {
namespace {

// Sums of 25 products of metre-sized numbers: rounding only [m, -].
constexpr double kRounding = 1e-12;

class FunctionGround : public GroundSurface {
 public:
  explicit FunctionGround(std::function<double(double, double)> z) : z_(std::move(z)) {}
  double height_m(double x_m, double y_m) const override { return z_(x_m, y_m); }

 private:
  std::function<double(double, double)> z_;
};

TEST(TyreFootprint, ThePatchIsTheChordOfTheDeflectedTyre) {
  // 12.4-24 rear tyre (R 0.565 m, 0.315 m wide) 20 mm deflected:
  // 2 sqrt(2 * 0.565 * 0.02 - 0.02^2) = 2 sqrt(0.0222) = 0.29799 m.
  const TyreFootprint rear = footprintOf(0.565, 0.315, 0.02);
  EXPECT_NEAR(rear.length_m, 0.29799, 1e-5);
  EXPECT_EQ(rear.width_m, 0.315);
  // Undeflected: no patch.
  EXPECT_EQ(footprintOf(0.565, 0.315, 0.0).length_m, 0.0);
}

TEST(TyreFootprint, ATiltedPlaneIsReproducedExactlyAtAnyHeading) {
  // z = 0.1 + 0.05 x - 0.02 y: normal (-0.05, 0.02, 1) / |.|.
  const FunctionGround ground([](double x, double y) { return 0.1 + 0.05 * x - 0.02 * y; });
  const TyreFootprint patch{0.3, 0.315};
  const Eigen::Vector3d normal = Eigen::Vector3d(-0.05, 0.02, 1.0).normalized();
  for (const double heading_rad : {0.0, 0.3, -1.2, 2.5}) {
    const Eigen::Vector3d axle(-std::sin(heading_rad), std::cos(heading_rad), 0.07);
    const SupportPlane plane = supportPlane(ground, patch, Eigen::Vector2d(2.0, -0.6), axle);
    EXPECT_NEAR(plane.point_W.z(), 0.1 + 0.05 * 2.0 + 0.02 * 0.6, kRounding) << heading_rad;
    EXPECT_NEAR((plane.normal_W - normal).norm(), 0.0, kRounding) << heading_rad;
  }
}

TEST(TyreFootprint, ASingleClodIsAveragedOverThePatch) {
  // A clod 20 mm high and 40 mm across under the patch centre: a point
  // wheel would ride 20 mm up it. Of the 5 x 5 samples 75 mm apart only
  // the centre one sees it, so the plane rises by 20 / 25 = 0.8 mm and,
  // the clod being central, does not tilt.
  const FunctionGround ground(
      [](double x, double y) { return std::hypot(x, y) < 0.02 ? 0.02 : 0.0; });
  const SupportPlane plane = supportPlane(ground, TyreFootprint{0.3, 0.3}, Eigen::Vector2d(0, 0),
                                          Eigen::Vector3d::UnitY());
  EXPECT_NEAR(plane.point_W.z(), 0.02 / 25.0, kRounding);
  EXPECT_NEAR(plane.normal_W.z(), 1.0, kRounding);
}

}  // namespace
}  // namespace rowsim::world
