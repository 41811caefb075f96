#include "sim/input/seed_text.hpp"

#include <charconv>

#include "sim/core/input_error.hpp"

namespace rowsim {

std::uint64_t parseSeed(const std::string& text, const std::string& where) {
  std::uint64_t seed = 0;
  const char* end = text.data() + text.size();
  const bool digits_only =
      !text.empty() && text.find_first_not_of("0123456789") == std::string::npos;
  // from_chars: exact, and refuses values beyond 2^64 - 1 instead of wrapping.
  const auto [stop, error] = std::from_chars(text.data(), end, seed);
  if (!digits_only || error != std::errc() || stop != end) {
    throw InputError(where, "'" + text + "': a seed must be " + kSeedRule);
  }
  return seed;
}

}  // namespace rowsim
