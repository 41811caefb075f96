#include "sim/model/mesh_path.hpp"

#include "sim/core/file_kind.hpp"
#include "sim/core/input_error.hpp"
#include "sim/geometry/triangle_mesh.hpp"

namespace rowsim::model {

namespace {

// package://NAME/REST on the package path: FOLDER/NAME/REST for the first
// FOLDER holding a folder NAME.
std::filesystem::path resolvePackageUri(const std::string& uri_rest,
                                        const std::filesystem::path& urdf_file,
                                        const PackagePath& packages, const std::string& where) {
  const auto slash = uri_rest.find('/');
  const std::string package = uri_rest.substr(0, slash);
  const std::string rest = slash == std::string::npos ? "" : uri_rest.substr(slash + 1);
  if (package.empty() || rest.empty() || package == "." || package == "..") {
    throw InputError(urdf_file, where + " is not package://PACKAGE/PATH");
  }
  // The path stays inside its package: package://p/../../../../etc/passwd
  // is no mesh of p's.
  const std::filesystem::path inside = std::filesystem::path(rest).lexically_normal();
  if (inside.is_absolute() || inside.empty() || *inside.begin() == "..") {
    throw InputError(urdf_file, where + " leaves its package '" + package +
                                    "' ('..' above the package's folder); a package:// path "
                                    "stays inside its package");
  }
  if (packages.empty()) {
    throw InputError(urdf_file, where +
                                    " needs a package path: set models.package_path to the "
                                    "folders holding package '" +
                                    package + "' (':' between folders)");
  }
  std::string looked_in;
  for (const std::filesystem::path& folder : packages) {
    std::error_code lookup;
    if (std::filesystem::is_directory(folder / package, lookup)) {
      return (folder / package / inside).lexically_normal();
    }
    looked_in += (looked_in.empty() ? "" : ", ") + folder.string();
  }
  throw InputError(urdf_file, where + ": no folder '" + package +
                                  "' in any folder of models.package_path (" + looked_in + ")");
}

}  // namespace

std::filesystem::path resolveMeshFile(const std::string& filename,
                                      const std::filesystem::path& urdf_file,
                                      const PackagePath& packages, const std::string& link_name) {
  const std::string where = "link '" + link_name + "': mesh '" + filename + "'";
  const std::string file_scheme = "file://";
  const std::string package_scheme = "package://";
  std::string path_text = filename;
  std::filesystem::path mesh_file;
  if (path_text.compare(0, package_scheme.size(), package_scheme) == 0) {
    mesh_file =
        resolvePackageUri(path_text.substr(package_scheme.size()), urdf_file, packages, where);
  } else {
    if (path_text.compare(0, file_scheme.size(), file_scheme) == 0) {
      path_text.erase(0, file_scheme.size());
    } else if (path_text.find("://") != std::string::npos) {
      throw InputError(urdf_file, where +
                                      " is a URI rowsim cannot resolve; give a path relative to "
                                      "the URDF's folder, a file:// or a package:// URI");
    }
    if (path_text.empty()) throw InputError(urdf_file, where + " has an empty file name");
    mesh_file = (std::filesystem::absolute(urdf_file).parent_path() / path_text).lexically_normal();
  }
  if (const std::string problem = notARegularFile(mesh_file); !problem.empty()) {
    // A name the system cannot look up (one too long) is a missing file too.
    const bool missing = problem == "no such file" || problem.rfind("cannot examine", 0) == 0;
    throw InputError(urdf_file,
                     where +
                         (missing ? ": no such file '" + mesh_file.string() + "'"
                                  : ": '" + mesh_file.string() + "' " + problem) +
                         " (paths are relative to the URDF's folder, package:// "
                         "URIs to models.package_path)" +
                         (missing && problem != "no such file" ? ": " + problem : std::string()));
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
