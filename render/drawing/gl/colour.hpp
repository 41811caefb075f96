// Colours: the linear RGB the renderer computes with, and the sRGB bytes it
// writes. Lighting mixes light linearly, so colours are given in linear
// space and encoded to sRGB once, at the end (the same transfer function runs
// on the GPU in the fragment shader).
#pragma once

#include <array>
#include <cstdint>

namespace rowsim::render {

// A linear colour; each channel 0..1 (1 = full intensity).
struct Rgb {
  float r = 0.0f;
  float g = 0.0f;
  float b = 0.0f;
};

// The sRGB transfer function (IEC 61966-2-1): a linear channel 0..1 to its
// encoded value 0..1. Values outside 0..1 are clamped first.
float linearToSrgb(float linear);

// A linear colour to the three sRGB bytes the renderer writes for it.
std::array<std::uint8_t, 3> toSrgb8(const Rgb& linear);

}  // namespace rowsim::render
