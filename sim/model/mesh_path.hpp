#pragma once
// Internal to rowsim_model: where a URDF's <mesh filename="..."> points.

#include <filesystem>
#include <string>

namespace rowsim::model {

// The absolute, existing file that `filename` names: a path relative to the
// URDF's folder, an absolute path, or a file:// URI of either. ROS
// package:// URIs and other schemes are refused, since rowsim has no package
// path to resolve them against. The file must load as a triangle mesh.
// Throws InputError naming `urdf_file`, `link_name` and the mesh.
std::filesystem::path resolveMeshFile(const std::string& filename,
                                      const std::filesystem::path& urdf_file,
                                      const std::string& link_name);

}  // namespace rowsim::model
