// Fuzz target: rg_create's configuration string (controller/include/rowguide/
// rowguide.h). rowguide.h promises: NULL on failure with a NUL-terminated
// reason, truncated to the buffer; "" on success; a controller that steps.

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>

#include "rowguide/rowguide.h"
#include "tests/fuzz/fuzz_support.hpp"

namespace {

// Fills the buffer with a non-NUL byte so that a missing terminator shows.
rg_controller* createWithBuffer(const std::string& config, char* error, std::size_t error_len) {
  std::memset(error, 'x', error_len);
  return rg_create(config.c_str(), error, error_len);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // An embedded NUL ends the C string there, as it would for any C host.
  const std::string config(reinterpret_cast<const char*>(data), size);

  char error[512];
  rg_controller* controller = createWithBuffer(config, error, sizeof error);
  FUZZ_REQUIRE(std::memchr(error, '\0', sizeof error) != nullptr);
  FUZZ_REQUIRE(controller != nullptr ? error[0] == '\0' : error[0] != '\0');

  char short_error[5];
  rg_controller* again = createWithBuffer(config, short_error, sizeof short_error);
  FUZZ_REQUIRE((again != nullptr) == (controller != nullptr));
  FUZZ_REQUIRE(std::memchr(short_error, '\0', sizeof short_error) != nullptr);
  FUZZ_REQUIRE(std::strncmp(short_error, error, sizeof short_error - 1) == 0);
  rg_destroy(again);

  if (controller != nullptr) {
    const rg_scan empty{nullptr, 0u, 0u, 0.0};
    rg_command command{};
    FUZZ_REQUIRE(rg_step(controller, &empty, &command) == RG_OK);
    FUZZ_REQUIRE(command.target_found == 0 && command.voltage_v == 0.0);
  }
  rg_destroy(controller);
  return 0;
}
