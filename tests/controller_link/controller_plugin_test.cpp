// Tests of sim/controller_link/controller_plugin: the built-in rowguide and the
// shared library librowguide.so loaded by path behave alike on the same
// synthetic scans, and every way of failing to load names the library or
// the configuration key.

#include "sim/controller_link/controller_plugin.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "sim/core/input_error.hpp"
#include "tests/support/temp_folder_test.hpp"

namespace rowsim::controller_link {
namespace {

namespace fs = std::filesystem;
using ::testing::AllOf;
using ::testing::HasSubstr;

constexpr double kPi = 3.14159265358979323846;
constexpr double kHeight_m = 0.4;  // mirror above the soil, as on the implement
// The intersection of a beam with the synthetic surface is found by
// bisection to this [m]: far below the sensor's millimetres.
constexpr double kBisection_m = 1e-9;

// Height of the surface above the soil datum at lateral y [m].
using Surface = std::function<double(double y_m)>;

Surface flat() {
  return [](double) { return 0.0; };
}
// The line-marker V-groove: 60 mm wide, 70 mm deep, centred at c.
Surface groove(double centre_m) {
  return
      [centre_m](double y) { return -0.07 * std::max(0.0, 1.0 - std::abs(y - centre_m) / 0.03); };
}
// A soybean canopy: a half ellipse 150 mm wide and 60 mm tall at c.
Surface canopy(double centre_m) {
  return [centre_m](double y) {
    const double u = (y - centre_m) / 0.075;
    return std::abs(u) < 1.0 ? 0.06 * std::sqrt(1.0 - u * u) : 0.0;
  };
}

// One face of 66 samples over +-26 deg: each the distance along the beam
// (0, sin a, -cos a) from the mirror to the surface, found by marching and
// bisection; returns beyond 0.25..0.75 m are invalid.
std::vector<rg_sample> scanOf(const Surface& surface) {
  std::vector<rg_sample> samples;
  const int count = 66;
  for (int i = 0; i < count; ++i) {
    const double alpha = (-26.0 + 52.0 * i / (count - 1)) * kPi / 180.0;
    const auto above = [&](double L) {  // beam point's height above the surface
      return kHeight_m - L * std::cos(alpha) - surface(L * std::sin(alpha));
    };
    double lo = 0.1;
    double hi = lo;
    while (above(hi) > 0 && hi < 1.0) hi += 0.0005;
    lo = hi - 0.0005;
    while (hi - lo > kBisection_m) {
      const double mid = 0.5 * (lo + hi);
      (above(mid) > 0 ? lo : hi) = mid;
    }
    const double L = 0.5 * (lo + hi);
    const bool valid = L >= 0.25 && L <= 0.75;
    samples.push_back({0.0, alpha, valid ? L : 0.0, valid ? 1 : 0});
  }
  return samples;
}

rg_scan scan(const std::vector<rg_sample>& samples, uint32_t face) {
  return rg_scan{samples.data(), static_cast<uint32_t>(samples.size()), face, 0.0714 * face};
}

const fs::path kPluginPath = ROWGUIDE_PLUGIN_PATH;

TEST(ControllerPlugin, BuiltInFindsNoTargetOnFlatSoilAndCommandsZero) {
  ControllerPlugin controller("", "");
  EXPECT_THAT(controller.name(), HasSubstr("built-in"));
  const std::vector<rg_sample> flat_scan = scanOf(flat());
  for (uint32_t face = 0; face < 5; ++face) {
    const rg_command command = controller.step(scan(flat_scan, face));
    EXPECT_EQ(command.target_found, 0);
    EXPECT_EQ(command.voltage_v, 0.0);
    EXPECT_EQ(command.target_y_m, 0.0);
  }
}

TEST(ControllerPlugin, BuiltInFindsAGrooveAndDrivesTowardsIt) {
  // Groove mode, moving average of one: the command follows each face. A
  // groove 50 mm left: voltage = gain * position = 0.06 V/mm * 50 mm = 3 V.
  ControllerPlugin controller("", "mode=groove;moving_average=1");
  const std::vector<rg_sample> left = scanOf(groove(0.05));
  const rg_command command = controller.step(scan(left, 0));
  ASSERT_EQ(command.target_found, 1);
  // The samples are 0.8 deg apart, 6 mm on the soil: the edges are
  // interpolated, so the centre is good to half a sample spacing.
  constexpr double kDetection_m = 0.003;
  // The voltage is one multiplication of the detected position.
  constexpr double kVoltage_v = 1e-9;
  EXPECT_NEAR(command.target_y_m, 0.05, kDetection_m);
  EXPECT_NEAR(command.voltage_v, 0.06 * command.target_y_m * 1000.0, kVoltage_v);
  // A groove to the right drives right.
  EXPECT_LT(controller.step(scan(scanOf(groove(-0.08)), 1)).voltage_v, 0.0);
}

TEST(ControllerPlugin, SharedLibraryBehavesLikeTheBuiltIn) {
  ASSERT_TRUE(fs::exists(kPluginPath)) << kPluginPath;
  for (const std::string config : {"", "mode=groove;moving_average=3;deadband_mm=10",
                                   "mode=row;lost_target=hold;gain_v_per_mm=0.1"}) {
    ControllerPlugin builtin("", config);
    ControllerPlugin shared(kPluginPath, config);
    EXPECT_EQ(shared.name(), kPluginPath.string());
    // A sequence of faces: flat soil, targets wandering across the window,
    // a loss, and back.
    std::vector<std::vector<rg_sample>> faces;
    faces.push_back(scanOf(flat()));
    for (int i = 0; i < 12; ++i) {
      const double y = 0.12 * std::sin(0.7 * i);
      faces.push_back(scanOf(i % 2 == 0 ? groove(y) : canopy(y)));
    }
    faces.push_back({});  // no samples at all
    faces.push_back(scanOf(groove(0.03)));
    faces.push_back(scanOf(canopy(-0.04)));
    int found = 0;
    for (uint32_t face = 0; face < faces.size(); ++face) {
      const rg_command a = builtin.step(scan(faces[face], face));
      const rg_command b = shared.step(scan(faces[face], face));
      // The same sources built into both: the same numbers, bit for bit.
      EXPECT_EQ(a.voltage_v, b.voltage_v) << "face " << face << " config '" << config << "'";
      EXPECT_EQ(a.target_y_m, b.target_y_m) << "face " << face;
      EXPECT_EQ(a.target_found, b.target_found) << "face " << face;
      found += a.target_found;
    }
    EXPECT_GT(found, 3) << "config '" << config << "'";  // the comparison saw real detections
  }
}

TEST(ControllerPlugin, MissingLibraryIsAnInputErrorNamingIt) {
  const fs::path missing = fs::temp_directory_path() / "no_such_rowguide_plugin.so";
  try {
    ControllerPlugin plugin(missing, "");
    FAIL() << "loaded a missing library";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), AllOf(HasSubstr(missing.string()), HasSubstr("not found")));
  }
}

TEST(ControllerPlugin, FileThatIsNotALibraryIsAnInputErrorNamingIt) {
  const test::TempFolder scratch("not_a_library");
  const fs::path text = scratch.path() / "not_a_library.so";
  std::ofstream(text) << "this is a text file, not an ELF shared object\n";
  try {
    ControllerPlugin plugin(text, "");
    ADD_FAILURE() << "loaded a text file";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), AllOf(HasSubstr(text.string()), HasSubstr("cannot load")));
  }
}

TEST(ControllerPlugin, LibraryWithoutTheAbiIsAnInputErrorNamingTheSymbol) {
  // Any shared library that is not a rowguide plugin: the C maths library.
  const fs::path libm = "/lib/x86_64-linux-gnu/libm.so.6";
  if (!fs::exists(libm)) GTEST_SKIP() << libm << " is not here";
  try {
    ControllerPlugin plugin(libm, "");
    FAIL() << "accepted libm as a controller";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), AllOf(HasSubstr(libm.string()), HasSubstr("rg_abi_version")));
  }
}

TEST(ControllerPlugin, BadConfigurationIsAnInputErrorNamingLibraryAndKey) {
  struct Case {
    std::string config;
    std::string key;
  };
  const Case cases[] = {
      {"deadband_mm=abc", "deadband_mm"},
      {"bogus_key=1", "bogus_key"},
      {"moving_average=0", "moving_average"},
      {"mode=maize", "mode"},
  };
  for (const Case& c : cases) {
    try {
      ControllerPlugin plugin(kPluginPath, c.config);
      ADD_FAILURE() << "accepted '" << c.config << "'";
    } catch (const InputError& e) {
      EXPECT_THAT(e.what(),
                  AllOf(HasSubstr(kPluginPath.string()), HasSubstr(c.key), HasSubstr(c.config)));
    }
    try {
      ControllerPlugin plugin("", c.config);
      ADD_FAILURE() << "built-in accepted '" << c.config << "'";
    } catch (const InputError& e) {
      EXPECT_THAT(e.what(), AllOf(HasSubstr("controller"), HasSubstr(c.key)));
    }
  }
}

}  // namespace
}  // namespace rowsim::controller_link
