#include "render/drawing/gl/colour.hpp"

#include <algorithm>
#include <cmath>

namespace rowsim::render {

float linearToSrgb(float linear) {
  const float c = std::clamp(linear, 0.0f, 1.0f);
  // Below the knee the curve is linear, so dark values keep their precision.
  constexpr float kLinearKnee = 0.0031308f;
  if (c <= kLinearKnee) {
    return 12.92f * c;
  }
  return 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
}

std::array<std::uint8_t, 3> toSrgb8(const Rgb& linear) {
  // Rounded to nearest, as OpenGL converts a float colour to an 8-bit channel.
  const auto toByte = [](float channel) {
    return static_cast<std::uint8_t>(std::lround(linearToSrgb(channel) * 255.0f));
  };
  return {toByte(linear.r), toByte(linear.g), toByte(linear.b)};
}

}  // namespace rowsim::render
