#include "render/drawing/scene/camera_presets.hpp"

#include <cmath>
#include <stdexcept>

namespace rowsim::render {
namespace {

struct Preset {
  const char* name;
  Eigen::Vector3d eye_S;   // eye, from the sensor along world axes [m]
  Eigen::Vector3d look_S;  // look-at point, from the sensor [m]
  Eigen::Vector3d up_W;
  double fov_y_deg;
};

const Preset kPresets[] = {
    {"chase", {-4.2, -2.2, 2.6}, {1.4, 0.0, -0.1}, {0, 0, 1}, 45},
    {"top", {0.0, 0.0, 2.6}, {0.0, 0.0, -0.4}, {1, 0, 0}, 55},
    {"sensor", {-0.70, -0.18, -0.20}, {0.05, 0.0, -0.40}, {0, 0, 1}, 50},
    {"side", {1.0, 4.5, 0.9}, {1.0, 0.0, 0.1}, {0, 0, 1}, 45},
};

const Preset& find(const std::string& name) {
  for (const Preset& p : kPresets) {
    if (name == p.name) return p;
  }
  throw std::invalid_argument("unknown camera '" + name + "'; expected chase, top, sensor or side");
}

}  // namespace

bool isCameraPreset(const std::string& name) {
  for (const Preset& p : kPresets) {
    if (name == p.name) return true;
  }
  return false;
}

Camera presetCamera(const scenario::RenderParams& params, const Eigen::Isometry3d& X_WS) {
  const Preset& preset = find(params.camera);
  // Presets follow the sensor's position and the machine's heading, not its
  // roll or pitch (a camera that shakes with the implement is unwatchable).
  const Eigen::Matrix3d R = X_WS.linear();
  const double yaw = std::atan2(R(1, 0), R(0, 0));
  const Eigen::Matrix3d heading =
      Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  Eigen::Vector3d eye = preset.eye_S;
  Eigen::Vector3d look = preset.look_S;
  if (params.eye_offset_x_m) eye.x() = *params.eye_offset_x_m;
  if (params.eye_offset_y_m) eye.y() = *params.eye_offset_y_m;
  if (params.eye_offset_z_m) eye.z() = *params.eye_offset_z_m;
  if (params.look_offset_x_m) look.x() = *params.look_offset_x_m;
  if (params.look_offset_y_m) look.y() = *params.look_offset_y_m;
  if (params.look_offset_z_m) look.z() = *params.look_offset_z_m;
  Camera camera;
  camera.eye_W = (X_WS.translation() + heading * eye).cast<float>();
  camera.target_W = (X_WS.translation() + heading * look).cast<float>();
  camera.up_W = (heading * preset.up_W).cast<float>();
  camera.fov_y_deg = static_cast<float>(params.fov_deg.value_or(preset.fov_y_deg));
  camera.near_m = 0.05f;
  camera.far_m = 60.0f;
  return camera;
}

}  // namespace rowsim::render
