// One mesh in GPU memory: interleaved positions and normals, a triangle
// index list, and the vertex array that binds them to the mesh shader.
#pragma once

#include "render/drawing/gl/gl_names.hpp"
#include "render/drawing/gl/mesh_data.hpp"

namespace rowsim::render {

class GpuMesh {
 public:
  // Uploads a mesh as static data. Throws std::invalid_argument (see
  // validateMeshData) for a malformed one: OpenGL would read past the
  // buffers. The owning context must be current.
  explicit GpuMesh(const MeshData& mesh);

  // Replaces the whole mesh, marking the buffers as often changed; the same
  // checks. On a throw the old mesh stays.
  void replace(const MeshData& mesh);

  // Draws all triangles with the currently bound program.
  void draw() const;
  long triangleCount() const { return index_count_ / 3; }

 private:
  void upload(const MeshData& mesh, GLenum usage);

  GlVertexArray vertex_array_;
  GlBuffer vertices_;  // x y z nx ny nz per vertex, float
  GlBuffer indices_;   // uint32 triangle list
  GLsizei index_count_ = 0;
};

}  // namespace rowsim::render
