// Tractor URDFs written the way ROS description packages are, run through
// rowsim's link roles (tractor.chassis_link, wheel_links, hitch_link or
// hitch_xyz_m) and models.package_path: tests/data/ros_packages holds a
// compact tractor (base_footprint -> base_link at the body centre, *_wheel
// names, a three_point_hitch link) and an orchard tractor (base_link at the
// rear axle, wheel_fl ... wheel_rr, no hitch link, rear wheels with visual
// cylinders only). Each must take its geometry from its own file and, in
// closed loop on the groove, keep the implement on it (implement RMS well
// below the tractor's weave).

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "sim/run/records.hpp"
#include "sim/run/simulation.hpp"
#include "sim/world/tractor.hpp"
#include "tests/run/short_run.hpp"

namespace rowsim::run {
namespace {

const std::string kPackages = std::string(ROWSIM_SOURCE_DIR) + "/tests/data/ros_packages";

struct ThirdPartyTractor {
  std::string name;
  std::vector<std::string> roles;  // scenario overrides naming its links
  double wheelbase_m;              // from its URDF, by hand
  Eigen::Vector3d p_C_hitch_m;     // hitch point from the rear axle centre, by hand [m]
};

std::vector<ThirdPartyTractor> tractors() {
  return {
      {"compact",
       {"tractor.urdf=" + kPackages + "/compact_tractor_description/urdf/compact_tractor.urdf",
        "tractor.chassis_link=base_link",
        "tractor.wheel_links=front_left_wheel, front_right_wheel, rear_left_wheel, "
        "rear_right_wheel",
        "tractor.hitch_link=three_point_hitch"},
       1.90,                                 // front 1.00, rear -0.90 from base_link
       Eigen::Vector3d(-0.72, 0.0, -0.12)},  // hitch (-1.62, 0, -0.32) less the rear axle
      {"orchard",
       {"tractor.urdf=" + kPackages + "/orchard_tractor_description/urdf/orchard_tractor.urdf",
        "tractor.chassis_link=base_link",
        "tractor.wheel_links=wheel_fl, wheel_fr, wheel_rl, wheel_rr",
        "tractor.hitch_xyz_m=-0.65, 0, -0.10"},
       1.60,
       Eigen::Vector3d(-0.65, 0.0, -0.10)},  // base_link is at the rear axle centre
  };
}

double rms(const std::vector<double>& values) {
  double sum = 0;
  for (const double v : values) sum += v * v;
  return std::sqrt(sum / static_cast<double>(values.size()));
}

TEST(ThirdPartyTractor, RosStyleTractorsKeepTheImplementOnTheGroove) {
  for (const ThirdPartyTractor& t : tractors()) {
    std::vector<std::string> overrides = t.roles;
    overrides.push_back("models.package_path=" + kPackages);
    overrides.push_back("tractor.run_length_m=10");
    overrides.push_back("field.length_m=20");
    const scenario::Scenario s =
        test::shippedScenario("scenarios/field/line_marker_1.0.yaml", overrides);
    Simulation sim(s);
    const world::Tractor* tractor = sim.stage().tractor();
    ASSERT_NE(tractor, nullptr);
    constexpr double kRounding_m = 1e-9;  // sums of URDF numbers
    EXPECT_NEAR(tractor->geometry().wheelbase_m, t.wheelbase_m, kRounding_m) << t.name;
    EXPECT_NEAR((tractor->geometry().p_C_hitch_m - t.p_C_hitch_m).norm(), 0.0, kRounding_m)
        << t.name;
    test::runToEnd(sim);
    std::vector<double> tractor_m, implement_m;
    for (const StationRow& row : *sim.stage().stations()) {
      tractor_m.push_back(row.tractor_offset_m);
      implement_m.push_back(row.implement_offset_m);
    }
    // The driver weaves about 50 mm RMS; the shipped tractor's implement
    // stays within 5-10 mm RMS of the groove here.
    EXPECT_GT(rms(tractor_m), 0.03) << t.name;
    EXPECT_LT(rms(implement_m), 0.3 * rms(tractor_m)) << t.name;
    RecordProperty(t.name + "_tractor_rms_mm", std::to_string(1e3 * rms(tractor_m)));
    RecordProperty(t.name + "_implement_rms_mm", std::to_string(1e3 * rms(implement_m)));
  }
}

}  // namespace
}  // namespace rowsim::run
