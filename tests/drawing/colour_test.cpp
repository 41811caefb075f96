#include "render/drawing/gl/colour.hpp"

#include <gtest/gtest.h>

namespace rowsim::render {
namespace {

// Single-precision evaluation of the sRGB curve.
constexpr float kTolerance = 1e-5f;

TEST(LinearToSrgb, FollowsTheStandardCurve) {
  EXPECT_NEAR(linearToSrgb(0.0f), 0.0f, kTolerance);
  EXPECT_NEAR(linearToSrgb(1.0f), 1.0f, kTolerance);
  // Reference values of IEC 61966-2-1, on both sides of the linear knee.
  EXPECT_NEAR(linearToSrgb(0.002f), 0.02584f, kTolerance);
  EXPECT_NEAR(linearToSrgb(0.5f), 0.735357f, kTolerance);
  EXPECT_NEAR(linearToSrgb(0.18f), 0.461356f, kTolerance);
}

TEST(LinearToSrgb, ClampsOutOfRangeValues) {
  EXPECT_EQ(linearToSrgb(-0.5f), 0.0f);
  EXPECT_NEAR(linearToSrgb(3.0f), 1.0f, kTolerance);
}

TEST(ToSrgb8, RoundsEachChannelToTheNearestByte) {
  const std::array<std::uint8_t, 3> expected{188, 0, 255};  // 0.735357 * 255 = 187.52
  EXPECT_EQ(toSrgb8({0.5f, 0.0f, 1.0f}), expected);
}

}  // namespace
}  // namespace rowsim::render
