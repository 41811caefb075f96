#pragma once
// The one rule for a seed written as text, wherever it is written: sim.seed
// in a scenario or sweep file, `--set sim.seed=...`, `--seed`. Decimal
// digits only (no sign, exponent or fraction), 0 .. 2^64 - 1, so that no
// text silently wraps or rounds to another seed.

#include <cstdint>
#include <string>

namespace rowsim {

// What a seed may be, as the error messages and `rowsim keys` say it.
inline constexpr char kSeedRule[] = "an integer in [0, 18446744073709551615]";

// The seed `text` spells. Throws InputError(where, ...) naming the text and
// the rule otherwise.
std::uint64_t parseSeed(const std::string& text, const std::string& where);

}  // namespace rowsim
