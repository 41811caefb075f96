#pragma once
// `rowsim run [SCENARIO.yaml] [--out DIR] [--seed N] [--controller LIB.so]
//             [--set key=value ...] [--render] [--quiet]`

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "sim/scenario/scenario.hpp"

namespace CLI {
class App;
}

namespace rowsim::app {

struct RunRequest {
  std::string scenario_file;        // the scenario file, when scenario_given
  bool scenario_given = false;      // false: the built-in default
  std::string scenario_origin;      // the file scenario_file copies (a sweep's snapshot); or empty
  std::string out_dir;              // empty: out/<scenario name>
  std::optional<std::string> seed;  // --seed as typed, checked by parseSeed
  std::string controller_library;   // --controller SPEC (sim/controller_link/controller_spec.hpp)
  bool realtime = false;            // --realtime
  std::vector<std::string> sets;    // key=value overrides
  bool render = false;
  bool quiet = false;
  bool no_report = false;      // skip plots and report.html (sweeps)
  bool summary_only = false;   // summary.json alone: no CSVs, plots or report (validate's cases)
  std::optional<int> threads;  // --threads; none: defaultRunThreads()
};

// The scenario a request asks for: file (or default), then every --set,
// then --seed, --controller and --render (the options win over the keys
// they name), then validated. Throws InputError.
scenario::Scenario prepareScenario(const RunRequest& request);

void addRunCommand(CLI::App& app, RunRequest& request);
// Exit code: 0 ran and every expectation held; 1 an expectation failed;
// throws InputError on bad input (main makes it exit 2 with the message).
int runCommand(const RunRequest& request);

}  // namespace rowsim::app
