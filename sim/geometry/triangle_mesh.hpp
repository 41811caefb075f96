#pragma once
// A plain indexed triangle mesh, the one mesh type rowsim passes between
// model loading, field generation, Bullet collision shapes and the renderer.
// The mesh does not know its frame: whoever owns one states it (a name like
// `mesh_W` for world frame, `leaflet_L` for a leaflet's own frame).

#include <Eigen/Geometry>
#include <array>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <vector>

namespace rowsim::geometry {

struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices_m;  // vertex positions [m, owner's frame]
  std::vector<std::array<std::uint32_t, 3>>
      triangles;  // indices into vertices_m, counter-clockwise from the front
};

// Reads any mesh file assimp reads (OBJ, STL, PLY, glTF, ...): faces are
// triangulated, identical vertices joined, every node's transform applied
// down the scene hierarchy, and all meshes merged into one. Points and lines
// are dropped. Coordinates are taken as written in the file and read as
// metres: no unit scaling, and no up-axis conversion (a Collada file's
// up_axis is ignored). assimp runs in a forked child process (see
// sim/os/forked_call.hpp) under meshImportTimeLimit(the file's size), so
// a file that crashes it or makes it loop is an error, not a crash or a
// hang of rowsim. An OBJ, STL, PLY or OFF file imported before, by this
// importer, is answered from the cache of imports without assimp
// (mesh_cache.hpp), the same mesh bit for bit. Throws rowsim::InputError
// naming the file when it is missing, cannot be read, crashes or outlasts
// the importer, or holds no triangle.
TriangleMesh loadTriangleMesh(const std::filesystem::path& file);
// The same with a given time limit for the import (tests, fuzzing).
TriangleMesh loadTriangleMesh(const std::filesystem::path& file,
                              std::chrono::milliseconds time_limit);

// How long an import of a file of this size may take: 10 s plus 1 s per MiB.
std::chrono::milliseconds meshImportTimeLimit(std::uintmax_t file_size_bytes);

// Moves every vertex v to X * v (X maps the mesh's current frame into the
// new one); the triangles are unchanged.
void transformMesh(TriangleMesh& mesh, const Eigen::Isometry3d& X);

// Appends src's triangles to dst (both in the same frame); src may be dst.
void appendMesh(TriangleMesh& dst, const TriangleMesh& src);

// Axis-aligned box around all vertices [m, mesh frame]; empty for a mesh
// without vertices.
Eigen::AlignedBox3d bounds(const TriangleMesh& mesh);

}  // namespace rowsim::geometry
