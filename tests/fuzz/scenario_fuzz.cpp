// Fuzz target: a scenario file and `--set` overrides, handled as `rowsim run`
// handles them (sim/app/commands/run_command.cpp). The input is the YAML text, then
// optionally a line "# --set" and one key=value override per line. The only
// acceptable failure is an InputError.

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <sstream>
#include <string>

#include "sim/core/input_error.hpp"
#include "sim/scenario/load.hpp"
#include "tests/fuzz/fuzz_support.hpp"

namespace {

constexpr const char* kOverridesMarker = "\n# --set\n";

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  const std::size_t marker = input.find(kOverridesMarker);
  const std::string yaml = input.substr(0, marker);
  std::istringstream overrides(marker == std::string::npos
                                   ? std::string()
                                   : input.substr(marker + std::strlen(kOverridesMarker)));

  const std::filesystem::path file = rowsim::fuzz::scratchFolder() / "scenario.yaml";
  rowsim::fuzz::writeFile(file, yaml);
  try {
    // No scenario text stands for `rowsim run` without a file.
    rowsim::scenario::Scenario s =
        yaml.empty() ? rowsim::scenario::defaultScenario() : rowsim::scenario::loadScenario(file);
    for (std::string line; std::getline(overrides, line);) {
      if (!line.empty()) rowsim::scenario::applyOverride(s, line, "--set " + line);
    }
    rowsim::scenario::validateScenario(s);
    FUZZ_REQUIRE(rowsim::scenario::scenarioToJson(s).is_object());
  } catch (const rowsim::InputError&) {
  }
  return 0;
}
