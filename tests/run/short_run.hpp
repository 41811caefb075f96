#pragma once
// Short in-process runs through sim/run's public API: a shipped scenario
// with `--set`-style overrides (a shorter run, a trace row every physics
// step), run to its end as the command line runs it, without output files.

#include <string>
#include <vector>

#include "sim/run/simulation.hpp"
#include "sim/scenario/load.hpp"
#include "sim/scenario/scenario.hpp"

namespace rowsim::test {

// The scenario at `relative_path` under the source tree, overridden by
// "dotted.key=value" assignments and checked as the command line checks it.
inline scenario::Scenario shippedScenario(const std::string& relative_path,
                                          const std::vector<std::string>& overrides) {
  scenario::Scenario s =
      scenario::loadScenario(std::string(ROWSIM_SOURCE_DIR) + "/" + relative_path);
  for (const std::string& assignment : overrides) scenario::applyOverride(s, assignment, "test");
  scenario::validateScenario(s);
  return s;
}

inline void runToEnd(run::Simulation& sim) {
  while (!sim.finished()) sim.step();
}

}  // namespace rowsim::test
