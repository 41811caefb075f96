// Step 2a: the robust soil line.
#include "soil_line.h"

#include <cmath>
#include <vector>

#include "check.h"

namespace rowguide {
namespace {

constexpr double kThreshold_m = 0.02;
// Exact points: only rounding separates the fit from the truth.
constexpr double kExactFit_m = 1e-9;

// Points every 4 mm over +-0.2 m on the line height = offset + slope * y,
// plus a bump of `bump_m` (+ up) over |y - bump_centre_m| < bump_half_width_m.
std::vector<ProfilePoint> line_with_bump(double offset_m, double slope, double bump_centre_m,
                                         double bump_half_width_m, double bump_m) {
  std::vector<ProfilePoint> points;
  for (int i = -50; i <= 50; ++i) {
    const double y_m = 0.004 * i;
    const bool on_bump = std::abs(y_m - bump_centre_m) < bump_half_width_m;
    points.push_back({y_m, offset_m + slope * y_m + (on_bump ? bump_m : 0.0)});
  }
  return points;
}

void plain_line_is_recovered(check::Checker& t) {
  const auto points = line_with_bump(-0.05, 0.1, 0.0, 0.0, 0.0);
  for (TargetSide side : {TargetSide::kAbove, TargetSide::kBelow}) {
    const auto soil = fit_soil_line(points, side, kThreshold_m);
    CHECK(t, soil.has_value());
    if (!soil) continue;
    CHECK_NEAR(t, soil->height_at_centre_m, -0.05, kExactFit_m);
    CHECK_NEAR(t, soil->slope, 0.1, kExactFit_m);
  }
}

void target_on_its_side_does_not_pull_the_line(check::Checker& t) {
  // A 60 mm tall block 100 mm wide near the swath's edge: a plain
  // least-squares line would be 15 mm high there and tilted toward it.
  const auto canopy = line_with_bump(0.01, -0.05, 0.13, 0.05, 0.06);
  const auto soil = fit_soil_line(canopy, TargetSide::kAbove, kThreshold_m);
  CHECK(t, soil.has_value());
  if (soil) {
    CHECK_NEAR(t, soil->height_at_centre_m, 0.01, kExactFit_m);
    CHECK_NEAR(t, soil->slope, -0.05, kExactFit_m);
  }
  // The same for a 70 mm deep cut in groove mode.
  const auto groove = line_with_bump(0.0, 0.02, -0.1, 0.03, -0.07);
  const auto groove_soil = fit_soil_line(groove, TargetSide::kBelow, kThreshold_m);
  CHECK(t, groove_soil.has_value());
  if (groove_soil) {
    CHECK_NEAR(t, groove_soil->height_at_centre_m, 0.0, kExactFit_m);
    CHECK_NEAR(t, groove_soil->slope, 0.02, kExactFit_m);
  }
}

void wide_target_near_the_edge_does_not_lift_the_line(check::Checker& t) {
  // A 250 mm wide, 60 mm tall block from -65 to +185 mm: almost two thirds
  // of the points, and all the soil on one side of it. A least-squares start
  // is pulled up and tilted toward it; the consensus start is not.
  const auto points = line_with_bump(0.0, 0.0, 0.06, 0.125, 0.06);
  const auto soil = fit_soil_line(points, TargetSide::kAbove, kThreshold_m);
  CHECK(t, soil.has_value());
  if (!soil) return;
  CHECK_NEAR(t, soil->height_at_centre_m, 0.0, kExactFit_m);
  CHECK_NEAR(t, soil->slope, 0.0, kExactFit_m);
}

void non_target_side_points_stay_soil(check::Checker& t) {
  // In row mode a 30 mm dip (a furrow, a wheel track) is soil, not target,
  // and is kept in the fit: 5 of 101 points 30 mm low pull the line down by
  // 1.5 mm. It must not become the reference that lifts all the rest of the
  // soil beyond the threshold.
  const auto points = line_with_bump(0.0, 0.0, 0.0, 0.01, -0.03);
  const auto soil = fit_soil_line(points, TargetSide::kAbove, kThreshold_m);
  constexpr double kDipPull_m = 5.0 * 0.03 / 101.0;
  CHECK(t, soil.has_value());
  if (soil) CHECK_NEAR(t, soil->height_at_centre_m, -kDipPull_m, kExactFit_m);
}

void a_stone_in_groove_mode_stays_soil(check::Checker& t) {
  // In groove mode the non-target side is above: a 40 mm stone 20 mm wide is
  // soil too and pulls the line up by 5 x 40 / 101 = 2 mm at the centre
  // (the mean, as the points are symmetric about y = 0), but the line does
  // not jump onto it.
  const auto points = line_with_bump(0.0, 0.0, -0.05, 0.01, 0.04);
  const auto soil = fit_soil_line(points, TargetSide::kBelow, kThreshold_m);
  constexpr double kStonePull_m = 5.0 * 0.04 / 101.0;
  CHECK(t, soil.has_value());
  if (soil) CHECK_NEAR(t, soil->height_at_centre_m, kStonePull_m, kExactFit_m);
}

void too_few_points_give_no_line(check::Checker& t) {
  std::vector<ProfilePoint> four = {{-0.1, 0.0}, {0.0, 0.0}, {0.1, 0.0}, {0.2, 0.0}};
  CHECK(t, !fit_soil_line(four, TargetSide::kAbove, kThreshold_m).has_value());
  four.push_back({0.3, 0.0});
  CHECK(t, fit_soil_line(four, TargetSide::kAbove, kThreshold_m).has_value());
}

void excess_sign_follows_the_target_side(check::Checker& t) {
  const SoilLine soil{0.01, 0.0};
  const ProfilePoint above{0.0, 0.05};
  CHECK_NEAR(t, excess_m(above, soil, TargetSide::kAbove), 0.04, kExactFit_m);
  CHECK_NEAR(t, excess_m(above, soil, TargetSide::kBelow), -0.04, kExactFit_m);
}

}  // namespace
}  // namespace rowguide

int main() {
  using namespace rowguide;
  check::Suite suite;
  suite.run("plain line is recovered", plain_line_is_recovered);
  suite.run("target on its side does not pull the line", target_on_its_side_does_not_pull_the_line);
  suite.run("wide target near the edge does not lift the line",
            wide_target_near_the_edge_does_not_lift_the_line);
  suite.run("non-target side points stay soil", non_target_side_points_stay_soil);
  suite.run("a stone in groove mode stays soil", a_stone_in_groove_mode_stays_soil);
  suite.run("too few points give no line", too_few_points_give_no_line);
  suite.run("excess sign follows the target side", excess_sign_follows_the_target_side);
  return suite.finish();
}
