#include "sim/app/commands/model_check_command.hpp"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <string>

#include "sim/model/robot_description.hpp"
#include "sim/run/part_params.hpp"
#include "sim/scenario/load.hpp"
#include "sim/world/ground_surface.hpp"
#include "sim/world/implement.hpp"
#include "sim/world/physics_world.hpp"
#include "sim/world/tractor.hpp"

namespace rowsim::app {
namespace {

// Level ground at z = 0, for building the tractor as a run would.
class FlatGround : public world::GroundSurface {
 public:
  double height_m(double, double) const override { return 0.0; }
};

std::string xyz(const Eigen::Vector3d& p) {
  char text[96];
  std::snprintf(text, sizeof text, "(%.3f, %.3f, %.3f)", p.x(), p.y(), p.z());
  return text;
}

bool hasJoint(const model::RobotDescription& urdf, const std::string& name) {
  for (const model::Joint& joint : urdf.joints) {
    if (joint.name == name) return true;
  }
  return false;
}

void checkTractor(const model::RobotDescription& urdf, const scenario::Scenario& s) {
  world::PhysicsWorld physics(s.sim.solver_iterations);
  const FlatGround ground;
  const world::TractorRoles roles = run::tractorRoles(s.tractor);
  const world::Tractor tractor(physics, urdf, roles, ground, Eigen::Isometry3d::Identity());
  const world::TractorGeometry& g = tractor.geometry();
  std::printf("tractor: chassis link '%s'; frame C at the rear wheels' centre\n",
              roles.chassis.c_str());
  std::printf("  mass %.1f kg (chassis with wheels), wheelbase %.3f m\n", g.mass_kg, g.wheelbase_m);
  const char* places[4] = {"front-left", "front-right", "rear-left", "rear-right"};
  for (std::size_t i = 0; i < g.wheels.size(); ++i) {
    const world::WheelGeometry& w = g.wheels[i];
    std::printf("  %-11s '%s' at %s m in C, radius %.3f m, width %.3f m%s\n", places[i],
                roles.wheels[i].c_str(), xyz(w.p_C_m).c_str(), w.radius_m, w.width_m,
                w.steered ? ", steered" : "");
  }
  std::printf("  hitch %s at %s m in C\n",
              roles.hitch_link ? ("link '" + *roles.hitch_link + "'").c_str() : "point",
              xyz(g.p_C_hitch_m).c_str());
}

void checkImplement(const model::RobotDescription& urdf, const scenario::Scenario& s) {
  world::PhysicsWorld physics(s.sim.solver_iterations);
  world::ImplementMount mount;
  mount.X_WF = Eigen::Isometry3d::Identity();
  mount.X_CarrierCom_F = Eigen::Isometry3d::Identity();
  mount.carrier = physics.addFixedMachineBody(mount.X_WF);
  mount.stroke_m = s.implement.stroke_mm * 1e-3;
  const world::ImplementRoles roles = run::implementRoles(s.implement);
  const world::Implement implement(physics, urdf, roles, mount);
  const model::Joint& slide = urdf.joint(roles.slide_joint);
  std::printf("implement: root (hitch frame) '%s'\n", urdf.root_link.c_str());
  std::printf("  slide joint '%s' along %s, limits %.3f to %.3f m, moves '%s' (%.1f kg)\n",
              slide.name.c_str(), xyz(slide.axis_J).c_str(), slide.lower, slide.upper,
              slide.child.c_str(), implement.mass_kg());
  const Eigen::Vector3d p_F_sensor = urdf.X_RootLink(roles.sensor_link).translation();
  std::printf("  sensor link '%s' at %s m in the hitch frame\n", roles.sensor_link.c_str(),
              xyz(p_F_sensor).c_str());
}

}  // namespace

void addModelCheckCommand(CLI::App& app, ModelCheckRequest& request) {
  CLI::App* check = app.add_subcommand(
      "model-check", "Check a tractor or implement URDF and print the roles rowsim finds in it");
  check->add_option("urdf", request.urdf, "the URDF model")->required();
  check->add_option("scenario", request.scenario_file,
                    "scenario whose link roles and package path apply (default: the defaults)");
  check->add_option("--set", request.sets,
                    "override a scenario key, e.g. --set tractor.chassis_link=base_link "
                    "(repeatable)");
}

int modelCheckCommand(const ModelCheckRequest& request) {
  scenario::Scenario s = request.scenario_file.empty()
                             ? scenario::defaultScenario()
                             : scenario::loadScenario(request.scenario_file);
  for (const std::string& set : request.sets) scenario::applyOverride(s, set, "--set " + set);
  scenario::validateScenario(s);
  // A path on the command line is the user's, from the working folder; only
  // one that is not there is looked up as a scenario's would be (the
  // shipped models).
  const std::filesystem::path given(request.urdf);
  std::error_code ec;
  const std::filesystem::path file = given.is_relative() && std::filesystem::exists(given, ec)
                                         ? std::filesystem::absolute(given)
                                         : s.resolve(request.urdf);
  const model::RobotDescription urdf = model::loadRobotDescription(file, s.packageFolders());
  std::printf("%s: robot '%s', %zu links, %zu joints, root '%s' (urdfdom's checks passed)\n",
              urdf.source.string().c_str(), urdf.name.c_str(), urdf.links.size(),
              urdf.joints.size(), urdf.root_link.c_str());
  if (hasJoint(urdf, s.implement.slide_joint)) {
    checkImplement(urdf, s);
  } else {
    checkTractor(urdf, s);
  }
  std::printf("ok: rowsim can run this model\n");
  return 0;
}

}  // namespace rowsim::app
