#include "render/reports/html/base64.hpp"

#include <cstdint>

namespace rowsim::report {

std::string base64Encode(const std::string& bytes) {
  static constexpr char kAlphabet[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string encoded;
  encoded.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  // Each 3 bytes become 4 characters of 6 bits each.
  for (; i + 3 <= bytes.size(); i += 3) {
    const std::uint32_t group =
        static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[i])) << 16 |
        static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[i + 1])) << 8 |
        static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[i + 2]));
    encoded += kAlphabet[(group >> 18) & 0x3f];
    encoded += kAlphabet[(group >> 12) & 0x3f];
    encoded += kAlphabet[(group >> 6) & 0x3f];
    encoded += kAlphabet[group & 0x3f];
  }
  // One or two bytes left: pad the last group with '='.
  const std::size_t left = bytes.size() - i;
  if (left > 0) {
    std::uint32_t group = static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[i])) << 16;
    if (left == 2)
      group |= static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[i + 1])) << 8;
    encoded += kAlphabet[(group >> 18) & 0x3f];
    encoded += kAlphabet[(group >> 12) & 0x3f];
    encoded += left == 2 ? kAlphabet[(group >> 6) & 0x3f] : '=';
    encoded += '=';
  }
  return encoded;
}

}  // namespace rowsim::report
