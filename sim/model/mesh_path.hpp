#pragma once
// Internal to rowsim_model: where a URDF's <mesh filename="..."> points.

#include <filesystem>
#include <string>

#include "sim/model/robot_description.hpp"

namespace rowsim::model {

// The absolute, existing file that `filename` names: a path relative to the
// URDF's folder, an absolute path, a file:// URI of either, or a ROS
// package://NAME/REST URI, REST in NAME under the first folder of `packages`
// holding a folder NAME. Other schemes are refused. The file must load as a
// triangle mesh. Throws InputError naming `urdf_file`, `link_name` and the
// mesh (and, for a package not found, the folders looked in).
std::filesystem::path resolveMeshFile(const std::string& filename,
                                      const std::filesystem::path& urdf_file,
                                      const PackagePath& packages, const std::string& link_name);

}  // namespace rowsim::model
