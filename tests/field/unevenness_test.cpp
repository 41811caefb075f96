// The field's ISO 8608 unevenness (sim/field/unevenness.hpp) against the
// standard's figures and a hand calculation of the band's variance.

#include "sim/field/unevenness.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace rowsim::field {
namespace {

TEST(Unevenness, ClassesAreIso8608sGeometricMeansFourTimesApart) {
  EXPECT_EQ(unevennessPsd_m3(UnevennessClass::kNone), 0.0);
  EXPECT_DOUBLE_EQ(unevennessPsd_m3(UnevennessClass::kA), 16e-6);
  EXPECT_DOUBLE_EQ(unevennessPsd_m3(UnevennessClass::kC), 256e-6);
  for (int c = 2; c < static_cast<int>(kUnevennessClassNames.size()); ++c) {
    EXPECT_DOUBLE_EQ(unevennessPsd_m3(static_cast<UnevennessClass>(c)),
                     4.0 * unevennessPsd_m3(static_cast<UnevennessClass>(c - 1)))
        << kUnevennessClassNames[static_cast<std::size_t>(c)];
  }
}

// By hand, class C over 0.5-20 m: the integral of 256e-6 (n / 0.1)^-2 dn
// from 0.05 to 2 cycle/m is 256e-6 * 0.01 * (20 - 0.5) = 4.992e-5 m^2,
// an RMS of 7.07 mm.
TEST(Unevenness, TheBandHoldsTheIntegralOfItsPsd) {
  UnevennessSpec spec;
  spec.psd_m3 = 256e-6;
  EXPECT_NEAR(unevennessVariance_m2(spec), 4.992e-5, 1e-12);
  EXPECT_NEAR(std::sqrt(unevennessVariance_m2(spec)) * 1e3, 7.07, 0.005);
}

// The mean square at a point over many surfaces is the band's integral.
// 2000 surfaces: the estimate's relative standard error is sqrt(2 / 2000)
// = 3.2 %, so 10 % is three of them; the midpoint rule over 200 bins is
// exact to 1e-4.
TEST(Unevenness, ItsMeanSquareOverSurfacesIsTheBandsVariance) {
  UnevennessSpec spec;
  spec.psd_m3 = 256e-6;
  spec.x_min_m = 3.0;
  spec.x_max_m = 3.1;
  spec.y_min_m = -0.4;
  spec.y_max_m = -0.3;
  double sum_m2 = 0.0;
  const int surfaces = 2000;
  for (int seed = 1; seed <= surfaces; ++seed) {
    const double z_m =
        generateUnevenness(spec, static_cast<std::uint64_t>(seed)).height_m(3.0, -0.4);
    sum_m2 += z_m * z_m;
  }
  EXPECT_NEAR(sum_m2 / surfaces / unevennessVariance_m2(spec), 1.0, 0.10);
}

TEST(Unevenness, OneSeedGivesOneSurfaceAndAnotherSeedAnother) {
  UnevennessSpec spec;
  spec.psd_m3 = 64e-6;
  spec.x_max_m = 4.0;
  spec.y_min_m = -1.2;
  spec.y_max_m = 1.2;
  const ElevationModel a = generateUnevenness(spec, 5);
  const ElevationModel b = generateUnevenness(spec, 5);
  const ElevationModel c = generateUnevenness(spec, 6);
  EXPECT_EQ(a.columns(), 41);
  EXPECT_EQ(a.rows(), 25);
  EXPECT_EQ(a.height_m(1.23, 0.45), b.height_m(1.23, 0.45));
  EXPECT_NE(a.height_m(1.23, 0.45), c.height_m(1.23, 0.45));
}

TEST(Unevenness, ASpecOutOfRangeIsNamed) {
  UnevennessSpec spec;
  spec.psd_m3 = 64e-6;
  spec.x_max_m = 1.0;
  spec.y_max_m = 1.0;
  spec.spacing_m = 0.2;  // over a fifth of the 0.5 m shortest wave
  try {
    generateUnevenness(spec, 1);
    ADD_FAILURE() << "a grid too coarse for the shortest wave was taken";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("UnevennessSpec.spacing_m"), std::string::npos)
        << e.what();
  }
  spec.spacing_m = 0.1;
  spec.wavelength_max_m = 0.4;
  EXPECT_THROW(generateUnevenness(spec, 1), std::invalid_argument);
}

}  // namespace
}  // namespace rowsim::field
