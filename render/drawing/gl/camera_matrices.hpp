// The matrices that take world points to OpenGL clip space for a Camera.
// View frame V (OpenGL convention): origin at the eye, x to the image's
// right, y to its top, looking along -z.
#pragma once

#include <Eigen/Core>

#include "render/drawing/gl/scene_types.hpp"

namespace rowsim::render {

// Throws std::invalid_argument naming the field unless the camera is finite,
// 0 < fov_y_deg < 180, 0 < near_m < far_m, eye and target differ and up_W is
// not parallel to the line of sight.
void validateCamera(const Camera& camera);

// X_VW: homogeneous transform of world points into the view frame [m].
Eigen::Matrix4f viewFromWorld(const Camera& camera);

// Perspective projection of view-frame points to clip space (gluPerspective);
// aspect = image width / height.
Eigen::Matrix4f clipFromView(const Camera& camera, float aspect);

}  // namespace rowsim::render
