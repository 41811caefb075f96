#include "sim/app/engines/case_inputs.hpp"

#include <exception>
#include <set>
#include <utility>

#include "sim/model/robot_description.hpp"
#include "sim/scenario/load.hpp"

namespace rowsim::app {

void readCaseInputs(const std::vector<Case>& cases) {
  std::set<std::pair<std::filesystem::path, std::filesystem::path>> files;
  for (const Case& c : cases) {
    if (!files.insert({c.scenario, c.origin}).second) continue;
    try {
      const scenario::Scenario s = scenario::loadScenario(c.scenario, c.origin);
      model::loadRobotDescription(s.resolve(s.implement.urdf), s.packageFolders());
      if (s.sim.type == scenario::SimType::kField) {
        model::loadRobotDescription(s.resolve(s.tractor.urdf), s.packageFolders());
      }
    } catch (const std::exception&) {
      // The case reads it again and reports what is wrong, in its own log.
    }
  }
}

}  // namespace rowsim::app
