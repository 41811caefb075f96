#pragma once
// Sweep files: a base scenario and the cases to run from it.
//
//   name: frequency_response
//   base: crank_base.yaml              # scenario file, relative to this file
//   set: {rig.cycles: 3}               # overrides for every case (optional)
//   grid:                              # every combination of these values...
//     controller.deadband_mm: [10, 20]
//     rig.frequency_hz: [0.025, 0.05, 0.1]
//   cases:                             # ...and/or an explicit list of override maps
//     - {rig.step_mm: 60}
//
// Every key and value is checked against the scenario schema before any
// case runs; a key may be given once in each mapping, and once across set
// and grid, or grid and cases.

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace rowsim::app {

// More cases than this need the user's say-so (`--max-cases`).
inline constexpr std::size_t kDefaultMaxSweepCases = 1000;

struct SweepCase {
  std::string label;  // e.g. "deadband_mm=10,frequency_hz=0.025"
  std::vector<std::pair<std::string, std::string>>
      sets;  // key, value exactly as written (what runs)
};

struct SweepSpec {
  std::string name;
  std::filesystem::path source;         // the sweep file
  std::filesystem::path base;           // the base scenario
  std::vector<std::string> swept_keys;  // keys that vary between cases, in file order
  std::vector<SweepCase> cases;
};

// Throws InputError naming the file, line and key, also when the sweep has
// more than `max_cases` cases. Its keys: sweepFileKeysMarkdown().
SweepSpec loadSweep(const std::filesystem::path& file,
                    std::size_t max_cases = kDefaultMaxSweepCases);

// A sweep file's top-level keys as a Markdown table (`rowsim keys sweep`).
std::string sweepFileKeysMarkdown();

}  // namespace rowsim::app
