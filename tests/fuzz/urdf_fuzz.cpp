// Fuzz target: the URDF loader (sim/model loadRobotDescription). The input is
// the URDF text; it sits beside a copy of the tractor's meshes/ folder, so a
// mesh named as in the shipped model resolves. The only acceptable failure is
// an InputError; a model that loads is a tree every link of which the root
// reaches.

#include <cstddef>
#include <cstdint>
#include <string>

#include "sim/core/input_error.hpp"
#include "sim/model/robot_description.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  const std::filesystem::path meshes =
      std::filesystem::path(ROWSIM_SOURCE_DIR) / "models/tractor/meshes";
  for (const auto& entry : std::filesystem::directory_iterator(meshes)) {
    rowsim::fuzz::copyFile(entry.path(),
                           rowsim::fuzz::scratchFolder() / "meshes" / entry.path().filename());
  }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::filesystem::path file = rowsim::fuzz::scratchFolder() / "fuzzed.urdf";
  rowsim::fuzz::writeFile(file, std::string(reinterpret_cast<const char*>(data), size));
  rowsim::model::RobotDescription robot;
  try {
    robot = rowsim::model::loadRobotDescription(file);
  } catch (const rowsim::InputError&) {
    return 0;
  }
  FUZZ_REQUIRE(!robot.links.empty() && robot.links.front().name == robot.root_link);
  for (const rowsim::model::Link& link : robot.links) {
    FUZZ_REQUIRE(robot.X_RootLink(link.name).matrix().allFinite());
  }
  for (const rowsim::model::Joint& joint : robot.joints) {
    FUZZ_REQUIRE(&robot.link(joint.parent) != &robot.link(joint.child));
  }
  return 0;
}
