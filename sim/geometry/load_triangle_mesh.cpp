// loadTriangleMesh: the one place rowsim talks to assimp.

#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <limits>
#include <string>

#include "sim/core/input_error.hpp"
#include "sim/geometry/triangle_mesh.hpp"

namespace rowsim::geometry {
namespace {

Eigen::Matrix4d toEigen(const aiMatrix4x4& m) {
  Eigen::Matrix4d e;
  e << m.a1, m.a2, m.a3, m.a4, m.b1, m.b2, m.b3, m.b4, m.c1, m.c2, m.c3, m.c4, m.d1, m.d2, m.d3, m.d4;
  return e;
}

// Appends the triangles of every mesh under `node`; X_FP maps the parent's
// frame into the file's root frame. A mesh referenced by several nodes is
// appended once per node, as the scene draws it.
void appendNode(const aiScene& scene, const aiNode& node, const Eigen::Matrix4d& X_FP, TriangleMesh& out,
                const std::filesystem::path& file) {
  const Eigen::Matrix4d X_FN = X_FP * toEigen(node.mTransformation);
  for (unsigned int i = 0; i < node.mNumMeshes; ++i) {
    const aiMesh& mesh = *scene.mMeshes[node.mMeshes[i]];
    if (out.vertices_m.size() + mesh.mNumVertices > std::numeric_limits<std::uint32_t>::max()) {
      throw InputError(file, "more vertices than a 32-bit index can address");
    }
    const auto offset = static_cast<std::uint32_t>(out.vertices_m.size());
    for (unsigned int v = 0; v < mesh.mNumVertices; ++v) {
      const aiVector3D& p = mesh.mVertices[v];
      const Eigen::Vector4d p_F = X_FN * Eigen::Vector4d(p.x, p.y, p.z, 1.0);
      const Eigen::Vector3d vertex_m = p_F.head<3>() / p_F.w();
      // A NaN or infinite vertex would poison every ray test and bounding box.
      if (!vertex_m.allFinite()) {
        throw InputError(file, "vertex " + std::to_string(v) + " of mesh '" + mesh.mName.C_Str() +
                                   "' is not a finite point (NaN or infinite in the file, or "
                                   "made so by a node's transform)");
      }
      out.vertices_m.push_back(vertex_m);
    }
    for (unsigned int f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines left by triangulation
      out.triangles.push_back({offset + face.mIndices[0], offset + face.mIndices[1], offset + face.mIndices[2]});
    }
  }
  for (unsigned int c = 0; c < node.mNumChildren; ++c) appendNode(scene, *node.mChildren[c], X_FN, out, file);
}

}  // namespace

TriangleMesh loadTriangleMesh(const std::filesystem::path& file) {
  std::error_code ec;  // a path that cannot even be examined counts as missing
  if (!std::filesystem::is_regular_file(file, ec)) {
    throw InputError(file, "mesh file not found (expected a file assimp reads: OBJ, STL, PLY, glTF, ...)");
  }
  Assimp::Importer importer;
  // Keep Collada coordinates as written: rowsim is z-up, and assimp would
  // otherwise turn a Z_UP file (Blender's export) into y-up.
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  // Validation first: a malformed file (e.g. an OFF face without indices)
  // must be an error, not reach a later step's assertion, which aborts.
  const aiScene* scene =
      importer.ReadFile(file.string(), aiProcess_ValidateDataStructure | aiProcess_Triangulate |
                                           aiProcess_JoinIdenticalVertices);
  if (scene == nullptr || scene->mRootNode == nullptr || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) != 0) {
    throw InputError(file, std::string("cannot read mesh: ") + importer.GetErrorString());
  }
  TriangleMesh mesh;
  appendNode(*scene, *scene->mRootNode, Eigen::Matrix4d::Identity(), mesh, file);
  if (mesh.triangles.empty()) throw InputError(file, "mesh file holds no triangles");
  return mesh;
}

}  // namespace rowsim::geometry
