#include "render/drawing/gl/camera_matrices.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <stdexcept>
#include <string>

#include "sim/core/units.hpp"

namespace rowsim::render {
namespace {

// Below this, |forward x up| leaves the image's roll undefined: up_W is
// (nearly) along the line of sight. sin(0.06 deg) is about 1e-3.
constexpr float kMinUpSine = 1e-3f;

}  // namespace

void validateCamera(const Camera& camera) {
  if (!camera.eye_W.allFinite() || !camera.target_W.allFinite() || !camera.up_W.allFinite()) {
    throw std::invalid_argument("Camera eye_W, target_W and up_W must be finite");
  }
  if (!(camera.fov_y_deg > 0.0f && camera.fov_y_deg < 180.0f)) {
    throw std::invalid_argument("Camera fov_y_deg is " + std::to_string(camera.fov_y_deg) +
                                "; expected a value in (0, 180) degrees");
  }
  if (!(camera.near_m > 0.0f && camera.far_m > camera.near_m && std::isfinite(camera.far_m))) {
    throw std::invalid_argument("Camera near_m/far_m are " + std::to_string(camera.near_m) + "/" +
                                std::to_string(camera.far_m) +
                                " m; expected 0 < near_m < far_m, both finite");
  }
  const Eigen::Vector3f line_of_sight = camera.target_W - camera.eye_W;
  if (line_of_sight.norm() == 0.0f) {
    throw std::invalid_argument("Camera eye_W equals target_W; expected distinct points");
  }
  if (camera.up_W.norm() == 0.0f ||
      line_of_sight.normalized().cross(camera.up_W.normalized()).norm() < kMinUpSine) {
    throw std::invalid_argument(
        "Camera up_W is zero or parallel to the line of sight (target_W - eye_W); expected a "
        "direction that sets the image's vertical");
  }
}

Eigen::Matrix4f viewFromWorld(const Camera& camera) {
  const Eigen::Vector3f forward = (camera.target_W - camera.eye_W).normalized();
  const Eigen::Vector3f right = forward.cross(camera.up_W).normalized();
  const Eigen::Vector3f image_up = right.cross(forward);
  Eigen::Matrix3f R_VW;
  R_VW.row(0) = right.transpose();
  R_VW.row(1) = image_up.transpose();
  R_VW.row(2) = -forward.transpose();
  Eigen::Matrix4f X_VW = Eigen::Matrix4f::Identity();
  X_VW.topLeftCorner<3, 3>() = R_VW;
  X_VW.topRightCorner<3, 1>() = -R_VW * camera.eye_W;
  return X_VW;
}

Eigen::Matrix4f clipFromView(const Camera& camera, float aspect) {
  const float focal = 1.0f / std::tan(0.5f * camera.fov_y_deg * kPiF / 180.0f);
  const float n = camera.near_m;
  const float f = camera.far_m;
  Eigen::Matrix4f P = Eigen::Matrix4f::Zero();
  P(0, 0) = focal / aspect;
  P(1, 1) = focal;
  P(2, 2) = (f + n) / (n - f);
  P(2, 3) = 2.0f * f * n / (n - f);
  P(3, 2) = -1.0f;
  return P;
}

}  // namespace rowsim::render
