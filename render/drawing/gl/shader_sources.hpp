// GLSL 3.30 core sources of the renderer's two programs.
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

}  // namespace rowsim::render
