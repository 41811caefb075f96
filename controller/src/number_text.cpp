#include "number_text.h"

#include <array>
#include <charconv>

namespace rowguide {

std::string number_text(double value) {
  // 32 characters hold any double in shortest form ("-2.2250738585072014e-308").
  std::array<char, 32> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  return std::string(buffer.data(), result.ptr);
}

}  // namespace rowguide
