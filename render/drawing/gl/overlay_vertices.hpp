// A vertex buffer refilled every frame with overlay vertices (position and
// colour), for lines and point-sprite markers.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "render/drawing/gl/colour.hpp"
#include "render/drawing/gl/gl_names.hpp"

namespace rowsim::render {

class OverlayVertices {
 public:
  // The owning context must be current.
  OverlayVertices();

  void clear();
  void add(const Eigen::Vector3f& p_W, const Rgb& colour);  // world frame [m], linear colour
  // Uploads what was added and draws it as `mode` (GL_LINES, GL_POINTS)
  // with the currently bound program; nothing if empty.
  void draw(GLenum mode);

 private:
  GlVertexArray vertex_array_;
  GlBuffer buffer_;
  std::vector<float> vertices_;  // x y z r g b per vertex
};

}  // namespace rowsim::render
