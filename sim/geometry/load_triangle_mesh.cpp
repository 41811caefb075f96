// loadTriangleMesh: the one place rowsim talks to assimp.

#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/version.h>

#include <algorithm>
#include <assimp/Importer.hpp>
#include <cctype>
#include <cstring>
#include <limits>
#include <optional>
#include <string>

#include "sim/core/input_error.hpp"
#include "sim/geometry/mesh_cache.hpp"
#include "sim/geometry/triangle_mesh.hpp"
#include "sim/os/forked_call.hpp"

namespace rowsim::geometry {
namespace {

Eigen::Matrix4d toEigen(const aiMatrix4x4& m) {
  Eigen::Matrix4d e;
  e << m.a1, m.a2, m.a3, m.a4, m.b1, m.b2, m.b3, m.b4, m.c1, m.c2, m.c3, m.c4, m.d1, m.d2, m.d3,
      m.d4;
  return e;
}

// Appends the triangles of every mesh under `node`; X_FP maps the parent's
// frame into the file's root frame. A mesh referenced by several nodes is
// appended once per node, as the scene draws it.
void appendNode(const aiScene& scene, const aiNode& node, const Eigen::Matrix4d& X_FP,
                TriangleMesh& out, const std::filesystem::path& file) {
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
      out.triangles.push_back(
          {offset + face.mIndices[0], offset + face.mIndices[1], offset + face.mIndices[2]});
    }
  }
  for (unsigned int c = 0; c < node.mNumChildren; ++c)
    appendNode(scene, *node.mChildren[c], X_FN, out, file);
}

// Validation first: a malformed file (e.g. an OFF face without indices)
// must be an error, not reach a later step's assertion, which aborts.
constexpr unsigned int kImportSteps =
    aiProcess_ValidateDataStructure | aiProcess_Triangulate | aiProcess_JoinIdenticalVertices;
// What a cached import was made by (mesh_cache.hpp). Raise the revision
// with any change to importWithAssimp, appendNode or serialize that
// changes an answer.
constexpr int kImportRevision = 1;

// Runs assimp on `file` (in the forked child). Throws InputError.
TriangleMesh importWithAssimp(const std::filesystem::path& file) {
  Assimp::Importer importer;
  // Keep Collada coordinates as written: rowsim is z-up, and assimp would
  // otherwise turn a Z_UP file (Blender's export) into y-up.
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  const aiScene* scene = importer.ReadFile(file.string(), kImportSteps);
  if (scene == nullptr || scene->mRootNode == nullptr ||
      (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) != 0) {
    throw InputError(file, std::string("cannot read mesh: ") + importer.GetErrorString());
  }
  TriangleMesh mesh;
  appendNode(*scene, *scene->mRootNode, Eigen::Matrix4d::Identity(), mesh, file);
  if (mesh.triangles.empty()) throw InputError(file, "mesh file holds no triangles");
  return mesh;
}

// The child's answer: vertex and triangle counts (two std::uint64_t), then
// the vertices (three doubles each) and the triangles (three std::uint32_t).
std::string serialize(const TriangleMesh& mesh) {
  const std::uint64_t counts[2] = {mesh.vertices_m.size(), mesh.triangles.size()};
  std::string bytes(
      sizeof counts + counts[0] * 3 * sizeof(double) + counts[1] * 3 * sizeof(std::uint32_t), '\0');
  char* out = bytes.data();
  std::memcpy(out, counts, sizeof counts);
  out += sizeof counts;
  for (const Eigen::Vector3d& v : mesh.vertices_m) {
    std::memcpy(out, v.data(), 3 * sizeof(double));
    out += 3 * sizeof(double);
  }
  for (const auto& t : mesh.triangles) {
    std::memcpy(out, t.data(), 3 * sizeof(std::uint32_t));
    out += 3 * sizeof(std::uint32_t);
  }
  return bytes;
}

TriangleMesh deserialize(const std::string& bytes, const std::filesystem::path& file) {
  std::uint64_t counts[2] = {0, 0};
  const auto broken = [&] {
    return InputError(file, "the mesh import sent back a malformed answer");
  };
  if (bytes.size() < sizeof counts) throw broken();
  std::memcpy(counts, bytes.data(), sizeof counts);
  const std::uint64_t vertex_bytes = 3 * sizeof(double), triangle_bytes = 3 * sizeof(std::uint32_t);
  if (counts[0] > bytes.size() / vertex_bytes || counts[1] > bytes.size() / triangle_bytes ||
      bytes.size() != sizeof counts + counts[0] * vertex_bytes + counts[1] * triangle_bytes) {
    throw broken();
  }
  TriangleMesh mesh;
  mesh.vertices_m.resize(counts[0]);
  mesh.triangles.resize(counts[1]);
  const char* in = bytes.data() + sizeof counts;
  for (Eigen::Vector3d& v : mesh.vertices_m) {
    std::memcpy(v.data(), in, vertex_bytes);
    in += vertex_bytes;
  }
  for (auto& t : mesh.triangles) {
    std::memcpy(t.data(), in, triangle_bytes);
    in += triangle_bytes;
  }
  return mesh;
}

std::string importerIdentity() {
  return "assimp " + std::to_string(aiGetVersionMajor()) + "." +
         std::to_string(aiGetVersionMinor()) + "." + std::to_string(aiGetVersionPatch()) +
         " revision " + std::to_string(aiGetVersionRevision()) + ", steps " +
         std::to_string(kImportSteps) + ", rowsim import " + std::to_string(kImportRevision);
}

// The cache for a file whose format holds all its geometry in the one file
// (a glTF's buffers and a Collada's instances may lie in other files, which
// an entry would not see change); none where no cache folder is named.
std::optional<MeshCache> cacheFor(const std::filesystem::path& file) {
  std::string extension = file.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (extension != ".obj" && extension != ".stl" && extension != ".ply" && extension != ".off") {
    return std::nullopt;
  }
  const std::optional<std::filesystem::path> folder = meshCacheFolder();
  if (!folder) return std::nullopt;
  return MeshCache(*folder, importerIdentity());
}

}  // namespace

std::chrono::milliseconds meshImportTimeLimit(std::uintmax_t file_size_bytes) {
  // assimp reads text meshes at tens of MB/s on a slow core: 1 s per MiB is
  // a wide margin, and 10 s covers start-up and small files under sanitizers.
  return std::chrono::seconds(10) + std::chrono::milliseconds(file_size_bytes / 1024 * 1000 / 1024);
}

TriangleMesh loadTriangleMesh(const std::filesystem::path& file) {
  std::error_code ec;  // no size (no such file): the overload below says so
  const std::uintmax_t size = std::filesystem::file_size(file, ec);
  return loadTriangleMesh(file, meshImportTimeLimit(ec ? 0 : size));
}

TriangleMesh loadTriangleMesh(const std::filesystem::path& file,
                              std::chrono::milliseconds time_limit) {
  std::error_code ec;  // a path that cannot even be examined counts as missing
  if (!std::filesystem::is_regular_file(file, ec)) {
    throw InputError(
        file, "mesh file not found (expected a file assimp reads: OBJ, STL, PLY, glTF, ...)");
  }
  const std::optional<MeshCache> cache = cacheFor(file);
  const std::optional<std::string> bytes = cache ? readFileBytes(file) : std::nullopt;
  if (bytes) {
    if (const std::optional<std::string> answer = cache->find(*bytes)) {
      return deserialize(*answer, file);
    }
  }
  const ForkedCallResult result =
      callForked([&file] { return serialize(importWithAssimp(file)); }, time_limit);
  switch (result.outcome) {
    case ForkedCallResult::Outcome::kReturned: {
      TriangleMesh mesh = deserialize(result.bytes, file);
      // Kept only if the file did not change while assimp read it.
      if (bytes && readFileBytes(file) == bytes) cache->store(*bytes, result.bytes);
      return mesh;
    }
    case ForkedCallResult::Outcome::kThrew:
      // The child's InputError already names the file; anything else does not.
      if (result.bytes.rfind(file.string() + ": ", 0) == 0) {
        throw InputError(file, result.bytes.substr(file.string().size() + 2));
      }
      throw InputError(file, "cannot read mesh: " + result.bytes);
    case ForkedCallResult::Outcome::kTimedOut:
      throw InputError(file,
                       "the mesh importer (assimp) did not finish reading this file within " +
                           std::to_string(time_limit.count() / 1000.0).substr(0, 5) +
                           " s; it is probably malformed (assimp 5.2.5 never returns on "
                           "some broken Collada and PLY files): re-export it, e.g. as OBJ or STL");
    case ForkedCallResult::Outcome::kDied:
      break;
  }
  throw InputError(file, "the mesh importer (assimp) crashed reading this file (its process " +
                             result.status.describe() +
                             "); the file is probably malformed: re-export it, e.g. as OBJ or STL");
}

}  // namespace rowsim::geometry
