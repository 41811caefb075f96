#include "sim/model/mesh_path.hpp"

#include "sim/core/input_error.hpp"
#include "sim/geometry/triangle_mesh.hpp"

namespace rowsim::model {

std::filesystem::path resolveMeshFile(const std::string& filename,
                                      const std::filesystem::path& urdf_file,
                                      const std::string& link_name) {
  const std::string where = "link '" + link_name + "': mesh '" + filename + "'";
  const std::string file_scheme = "file://";
  std::string path_text = filename;
  if (path_text.compare(0, file_scheme.size(), file_scheme) == 0) {
    path_text.erase(0, file_scheme.size());
  } else if (path_text.find("://") != std::string::npos) {
    throw InputError(urdf_file, where +
                                    " is a URI rowsim cannot resolve (package:// needs a ROS "
                                    "package path); give a path relative to the URDF's folder");
  }
  if (path_text.empty()) throw InputError(urdf_file, where + " has an empty file name");

  const std::filesystem::path mesh_file =
      (std::filesystem::absolute(urdf_file).parent_path() / path_text).lexically_normal();
  std::error_code lookup;  // set for a name the system cannot look up, e.g. one too long
  if (!std::filesystem::is_regular_file(mesh_file, lookup)) {
    throw InputError(urdf_file, where + ": no such file '" + mesh_file.string() +
                                    "' (paths are relative to the URDF's folder)" +
                                    (lookup ? ": " + lookup.message() : std::string()));
  }
  // Loaded once here, so that a corrupt mesh fails every run, not only a
  // rendered one (the meshes are small).
  try {
    geometry::loadTriangleMesh(mesh_file);
  } catch (const InputError& e) {
    throw InputError(urdf_file, where + " does not load: " + e.what());
  }
  return mesh_file;
}

}  // namespace rowsim::model
