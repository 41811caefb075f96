#pragma once
// Camera presets, placed relative to the laser sensor (world frame, metres):
//   chase  behind and above the implement, looking past the tractor
//   top    straight down on the implement and the row
//   sensor close on the scan across the row, from under the toolbars
//   side   from the left, the whole machine in profile
// Each can be moved by the scenario's render.eye_* / render.look_* offsets
// and render.fov_deg.

#include <Eigen/Geometry>
#include <string>

#include "render/drawing/gl/scene_types.hpp"
#include "sim/scenario/scenario.hpp"

namespace rowsim::render {

bool isCameraPreset(const std::string& name);

// The camera for a preset around a sensor pose, with the scenario's offsets.
Camera presetCamera(const scenario::RenderParams& params, const Eigen::Isometry3d& X_WS);

}  // namespace rowsim::render
