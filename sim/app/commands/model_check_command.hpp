#pragma once
// `rowsim model-check URDF [SCENARIO.yaml] [--set KEY=VALUE ...]`: a quick
// check of a machine model before a run. It reads the URDF as a run would
// (urdfdom's parse, as check_urdf makes it, and rowsim's own checks), with
// the scenario's link roles and package path, builds it in a physics world,
// and prints the roles it found: for a tractor the chassis, each wheel's
// position, radius and width, the masses and the hitch point; for an
// implement (a URDF with the scenario's slide joint) the slide, the moving
// frame's mass and the sensor's mount. Exit 2 with the reason on bad input.

#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace rowsim::app {

struct ModelCheckRequest {
  std::string urdf;               // the model to check
  std::string scenario_file;      // its roles and package path (empty: the defaults)
  std::vector<std::string> sets;  // --set KEY=VALUE overrides, applied in order
};

void addModelCheckCommand(CLI::App& app, ModelCheckRequest& request);
int modelCheckCommand(const ModelCheckRequest& request);

}  // namespace rowsim::app
