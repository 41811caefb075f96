#include "render/drawing/gl/gpu_mesh.hpp"

#include <cstdint>
#include <vector>

namespace rowsim::render {
namespace {

constexpr GLuint kPositionAttribute = 0;
constexpr GLuint kNormalAttribute = 1;
constexpr GLsizei kVertexStride_bytes = 6 * sizeof(float);

}  // namespace

GpuMesh::GpuMesh(const MeshData& mesh) {
  gl::BindVertexArray(vertex_array_.get());
  gl::BindBuffer(GL_ARRAY_BUFFER, vertices_.get());
  gl::EnableVertexAttribArray(kPositionAttribute);
  gl::VertexAttribPointer(kPositionAttribute, 3, GL_FLOAT, GL_FALSE, kVertexStride_bytes, nullptr);
  gl::EnableVertexAttribArray(kNormalAttribute);
  gl::VertexAttribPointer(kNormalAttribute, 3, GL_FLOAT, GL_FALSE, kVertexStride_bytes,
                          reinterpret_cast<const void*>(3 * sizeof(float)));
  // The element buffer binding is part of the vertex array's state.
  gl::BindBuffer(GL_ELEMENT_ARRAY_BUFFER, indices_.get());
  upload(mesh, GL_STATIC_DRAW);
}

void GpuMesh::replace(const MeshData& mesh) {
  gl::BindVertexArray(vertex_array_.get());
  upload(mesh, GL_DYNAMIC_DRAW);
}

void GpuMesh::upload(const MeshData& mesh, GLenum usage) {
  validateMeshData(mesh);
  std::vector<float> interleaved;
  interleaved.reserve(6 * mesh.positions_m.size());
  for (std::size_t i = 0; i < mesh.positions_m.size(); ++i) {
    const Eigen::Vector3f& p = mesh.positions_m[i];
    const Eigen::Vector3f& n = mesh.normals[i];
    interleaved.insert(interleaved.end(), {p.x(), p.y(), p.z(), n.x(), n.y(), n.z()});
  }
  gl::BindBuffer(GL_ARRAY_BUFFER, vertices_.get());
  gl::BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(interleaved.size() * sizeof(float)),
                 interleaved.data(), usage);
  gl::BufferData(GL_ELEMENT_ARRAY_BUFFER,
                 static_cast<GLsizeiptr>(mesh.indices.size() * sizeof(std::uint32_t)),
                 mesh.indices.data(), usage);
  index_count_ = static_cast<GLsizei>(mesh.indices.size());
}

void GpuMesh::draw() const {
  gl::BindVertexArray(vertex_array_.get());
  gl::DrawElements(GL_TRIANGLES, index_count_, GL_UNSIGNED_INT, nullptr);
}

}  // namespace rowsim::render
