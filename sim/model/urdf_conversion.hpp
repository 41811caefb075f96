#pragma once
// Internal to rowsim_model: urdfdom's model turned into a RobotDescription,
// with the checks urdfdom does not make (positive mass, a physical inertia,
// positive shape sizes, existing mesh files, a usable joint axis).

#include <urdf_model/model.h>

#include <filesystem>

#include "sim/model/robot_description.hpp"

namespace rowsim::model {

// `source` is the URDF file the model came from; errors name it. package://
// mesh URIs are looked up in `packages`.
RobotDescription toRobotDescription(const urdf::ModelInterface& model,
                                    const std::filesystem::path& source,
                                    const PackagePath& packages);

}  // namespace rowsim::model
