// Fuzz target: a sweep file (sim/app/studies/sweep.hpp loadSweep). The input is the
// sweep file's text; it sits beside copies of the shipped indoor scenarios,
// so `base: step_base.yaml` or `base: crank_base.yaml` finds its base. The
// only acceptable failure is an InputError.

#include <cstddef>
#include <cstdint>
#include <string>

#include "sim/app/studies/sweep.hpp"
#include "sim/core/input_error.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  const std::filesystem::path indoor =
      std::filesystem::path(ROWSIM_SOURCE_DIR) / "scenarios/indoor";
  for (const auto& entry : std::filesystem::directory_iterator(indoor)) {
    rowsim::fuzz::copyFile(entry.path(), rowsim::fuzz::scratchFolder() / entry.path().filename());
  }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::filesystem::path file = rowsim::fuzz::scratchFolder() / "fuzzed_sweep.yaml";
  rowsim::fuzz::writeFile(file, std::string(reinterpret_cast<const char*>(data), size));
  try {
    const rowsim::app::SweepSpec spec = rowsim::app::loadSweep(file);
    FUZZ_REQUIRE(!spec.cases.empty());
  } catch (const rowsim::InputError&) {
  }
  return 0;
}
