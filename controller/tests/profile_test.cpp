// Step 1: samples to cross-section points.
#include "profile.h"

#include <cmath>
#include <vector>

#include "check.h"

namespace rowguide {
namespace {

// Only rounding of sin/cos separates the results from the exact values.
constexpr double kRounding_m = 1e-12;
constexpr double kPi = 3.14159265358979323846;

void geometry_follows_the_thesis(check::Checker& t) {
  // alpha = 0 straight down, + toward the left; y = L sin(alpha),
  // height = h - L cos(alpha).
  const std::vector<Sample> samples = {
      {0.0, 0.0, 0.4, true},         // nadir, on the nominal soil
      {0.0, kPi / 6.0, 0.2, true},   // 30 deg to the left, 0.2 m away
      {0.0, -kPi / 6.0, 0.3, true},  // 30 deg to the right, 0.3 m away
  };
  std::vector<ProfilePoint> profile;
  build_profile(samples.data(), samples.size(), 0.4, &profile);
  CHECK(t, profile.size() == 3);
  if (profile.size() != 3) return;
  // Sorted by y: right (negative) first.
  CHECK_NEAR(t, profile[0].y_m, -0.15, kRounding_m);
  CHECK_NEAR(t, profile[0].height_m, 0.4 - 0.3 * std::cos(kPi / 6.0), kRounding_m);
  CHECK_NEAR(t, profile[1].y_m, 0.0, kRounding_m);
  CHECK_NEAR(t, profile[1].height_m, 0.0, kRounding_m);
  CHECK_NEAR(t, profile[2].y_m, 0.1, kRounding_m);
  CHECK_NEAR(t, profile[2].height_m, 0.4 - 0.2 * std::cos(kPi / 6.0), kRounding_m);
}

void unusable_samples_are_skipped(check::Checker& t) {
  const std::vector<Sample> samples = {
      {0.0, 0.1, 0.4, false},      // flagged invalid
      {0.0, 0.0, 0.0, true},       // zero range
      {0.0, 0.0, -0.3, true},      // negative range
      {0.0, NAN, 0.4, true},       // broken encoder reading
      {0.0, 0.0, INFINITY, true},  // broken range reading
      {0.0, 0.05, 0.41, true},     // the only good one
  };
  std::vector<ProfilePoint> profile = {{1.0, 1.0}};  // stale content is replaced
  build_profile(samples.data(), samples.size(), 0.4, &profile);
  CHECK(t, profile.size() == 1);
  CHECK(t, !profile.empty() && profile[0].y_m == 0.41 * std::sin(0.05));
}

void no_samples_no_points(check::Checker& t) {
  std::vector<ProfilePoint> profile = {{1.0, 1.0}};
  build_profile(nullptr, 0, 0.4, &profile);
  CHECK(t, profile.empty());
}

void points_at_equal_y_keep_the_sweep_order(check::Checker& t) {
  // Beams that land at the same y (here all straight down, so y is exactly
  // 0) stay in sweep order: on a wall that order is the wall's height order,
  // which edge interpolation relies on.
  const std::vector<Sample> samples = {
      {0.0, 0.0, 0.34, true}, {0.0, 0.0, 0.37, true}, {0.0, 0.0, 0.40, true}};
  std::vector<ProfilePoint> profile;
  build_profile(samples.data(), samples.size(), 0.4, &profile);
  CHECK(t, profile.size() == 3);
  if (profile.size() != 3) return;
  CHECK_NEAR(t, profile[0].height_m, 0.06, kRounding_m);
  CHECK_NEAR(t, profile[1].height_m, 0.03, kRounding_m);
  CHECK_NEAR(t, profile[2].height_m, 0.0, kRounding_m);
}

}  // namespace
}  // namespace rowguide

int main() {
  using namespace rowguide;
  check::Suite suite;
  suite.run("geometry follows the thesis", geometry_follows_the_thesis);
  suite.run("unusable samples are skipped", unusable_samples_are_skipped);
  suite.run("no samples, no points", no_samples_no_points);
  suite.run("points at equal y keep the sweep order", points_at_equal_y_keep_the_sweep_order);
  return suite.finish();
}
