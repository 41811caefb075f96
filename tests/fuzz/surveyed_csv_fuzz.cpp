// Fuzz target: the surveyed-line and surveyed-plants CSV readers with the
// checks `rowsim run` makes of them (field.line_csv: the spline through the
// points and the curve between them; field.plants_csv: every plant on the
// field with a physical size). Byte 0 picks the file (even: line, odd:
// plants); the rest is the CSV text. The only acceptable failure is an
// InputError.

#include <cstddef>
#include <cstdint>
#include <string>

#include "sim/core/input_error.hpp"
#include "sim/scenario/load.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const bool plants = (data[0] & 1) != 0;
  const std::string csv(reinterpret_cast<const char*>(data) + 1, size - 1);
  const std::filesystem::path file = rowsim::fuzz::scratchFolder() / "survey.csv";
  rowsim::fuzz::writeFile(file, csv);
  try {
    rowsim::scenario::Scenario s = rowsim::scenario::defaultScenario();
    if (plants) {
      rowsim::scenario::applyOverride(s, "field.target=row", "fuzz");
      rowsim::scenario::applyOverride(s, "field.plants_csv=" + file.string(), "fuzz");
    } else {
      rowsim::scenario::applyOverride(s, "field.line_csv=" + file.string(), "fuzz");
    }
    rowsim::scenario::validateScenario(s);
  } catch (const rowsim::InputError&) {
  }
  return 0;
}
