// GLSL 3.30 core sources of the renderer's programs.
#pragma once

#include <string>

namespace rowsim::render {

// Lit meshes: Lambert from the sun plus a hemisphere ambient, written as
// sRGB. Attributes: 0 position (mesh frame, m), 1 normal (mesh frame).
std::string meshVertexShaderSource();
std::string meshFragmentShaderSource();

// Unlit overlays (lines, round point-sprite markers), written as sRGB.
// Attributes: 0 position (world frame, m), 1 linear colour.
std::string overlayVertexShaderSource();
std::string overlayFragmentShaderSource();

// Fast approximate anti-aliasing (FXAA, after T. Lottes, 2009), a pass over
// the finished single-sample image: where the luma of a pixel's diagonal
// neighbours says an edge crosses it, the pixel is blended along the edge.
// The vertex shader draws one triangle over the whole image from
// gl_VertexID alone (no attributes). Uniforms: u_image (the sRGB image,
// linear filtering), u_texel_size (1 / image size).
std::string fxaaVertexShaderSource();
std::string fxaaFragmentShaderSource();

}  // namespace rowsim::render
