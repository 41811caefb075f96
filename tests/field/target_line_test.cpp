#include "sim/field/target_line.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace rowsim::field {
namespace {

constexpr double kRoundingTolerance =
    1e-12;  // closed-form values of metre-sized quantities [m or rad]
constexpr double kFiniteDifferenceStep_m = 1e-6;
constexpr double kDerivativeTolerance =
    1e-8;  // central difference error, O(step^2) plus rounding / step

TargetLine meanderingLine() {
  TargetLine line;
  line.offset_y_m = 0.2;
  line.meander_amplitude_m = 0.05;
  line.meander_wavelength_m = 8.0;
  line.meander_phase_rad = 0.3;
  return line;
}

TEST(TargetLine, StraightLineStaysAtItsOffset) {
  TargetLine line;
  line.offset_y_m = -0.15;
  for (const double x_m : {-3.0, 0.0, 7.5}) {
    EXPECT_EQ(line.y_m(x_m), -0.15);
    EXPECT_EQ(line.heading_rad(x_m), 0.0);
  }
}

TEST(TargetLine, MeanderIsTheDocumentedSine) {
  const TargetLine line = meanderingLine();
  // Crest where 2 pi x / wavelength + phase = pi / 2.
  const double crest_x_m =
      (M_PI / 2 - line.meander_phase_rad) * line.meander_wavelength_m / (2 * M_PI);
  EXPECT_NEAR(line.y_m(crest_x_m), 0.25, kRoundingTolerance);
  EXPECT_NEAR(line.heading_rad(crest_x_m), 0.0, kRoundingTolerance);
  EXPECT_NEAR(line.y_m(crest_x_m + 0.5 * line.meander_wavelength_m), 0.15, kRoundingTolerance);
}

TEST(TargetLine, HeadingIsTheDirectionOfTheLine) {
  const TargetLine line = meanderingLine();
  for (const double x_m : {0.0, 1.3, 4.0, 9.9}) {
    const double slope =
        (line.y_m(x_m + kFiniteDifferenceStep_m) - line.y_m(x_m - kFiniteDifferenceStep_m)) /
        (2 * kFiniteDifferenceStep_m);
    EXPECT_NEAR(std::tan(line.heading_rad(x_m)), slope, kDerivativeTolerance) << "x = " << x_m;
  }
}

TEST(PointBesideLine, LiesOnTheLeftNormalAtTheOffsetDistance) {
  const TargetLine line = meanderingLine();
  for (const double x_m : {0.0, 1.3, 4.0}) {
    for (const double offset_m : {-0.6, 0.6}) {
      const Eigen::Vector2d on_line(x_m, line.y_m(x_m));
      const Eigen::Vector2d tangent(std::cos(line.heading_rad(x_m)),
                                    std::sin(line.heading_rad(x_m)));
      const Eigen::Vector2d step = pointBesideLine(line, x_m, offset_m) - on_line;
      EXPECT_NEAR(step.norm(), std::abs(offset_m), kRoundingTolerance);
      EXPECT_NEAR(step.dot(tangent), 0.0, kRoundingTolerance);
      const double cross =
          tangent.x() * step.y() - tangent.y() * step.x();  // > 0: left of the tangent
      EXPECT_NEAR(cross, offset_m, kRoundingTolerance);
    }
  }
}

TEST(CheckTargetLine, NamesTheBadField) {
  TargetLine line;
  line.meander_wavelength_m = 0.0;
  try {
    checkTargetLine(line, "Spec");
    FAIL() << "wavelength 0 accepted";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("Spec.line.meander_wavelength_m"), std::string::npos)
        << error.what();
  }
  line = TargetLine{};
  line.meander_amplitude_m = -0.1;
  EXPECT_THROW(checkTargetLine(line, "Spec"), std::invalid_argument);
  EXPECT_NO_THROW(checkTargetLine(meanderingLine(), "Spec"));
}

}  // namespace
}  // namespace rowsim::field
