#include "render/drawing/gl/overlay_vertices.hpp"

namespace rowsim::render {
namespace {

constexpr GLuint kPositionAttribute = 0;
constexpr GLuint kColourAttribute = 1;
constexpr int kFloatsPerVertex = 6;
constexpr GLsizei kVertexStride_bytes = kFloatsPerVertex * sizeof(float);

}  // namespace

OverlayVertices::OverlayVertices() {
  gl::BindVertexArray(vertex_array_.get());
  gl::BindBuffer(GL_ARRAY_BUFFER, buffer_.get());
  gl::EnableVertexAttribArray(kPositionAttribute);
  gl::VertexAttribPointer(kPositionAttribute, 3, GL_FLOAT, GL_FALSE, kVertexStride_bytes, nullptr);
  gl::EnableVertexAttribArray(kColourAttribute);
  gl::VertexAttribPointer(kColourAttribute, 3, GL_FLOAT, GL_FALSE, kVertexStride_bytes,
                          reinterpret_cast<const void*>(3 * sizeof(float)));
}

void OverlayVertices::clear() { vertices_.clear(); }

void OverlayVertices::add(const Eigen::Vector3f& p_W, const Rgb& colour) {
  vertices_.insert(vertices_.end(), {p_W.x(), p_W.y(), p_W.z(), colour.r, colour.g, colour.b});
}

void OverlayVertices::draw(GLenum mode) {
  if (vertices_.empty()) {
    return;
  }
  gl::BindVertexArray(vertex_array_.get());
  gl::BindBuffer(GL_ARRAY_BUFFER, buffer_.get());
  gl::BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices_.size() * sizeof(float)),
                 vertices_.data(), GL_STREAM_DRAW);
  gl::DrawArrays(mode, 0, static_cast<GLsizei>(vertices_.size() / kFloatsPerVertex));
}

}  // namespace rowsim::render
