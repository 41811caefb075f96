#include "render/drawing/gl/offscreen_framebuffer.hpp"

#include <algorithm>
#include <cstddef>
#include <sstream>
#include <stdexcept>

namespace rowsim::render {
namespace {

void requireComplete(GLenum target, const char* what) {
  const GLenum status = gl::CheckFramebufferStatus(target);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    std::ostringstream message;
    message << "OpenGL " << what << " framebuffer is incomplete (status 0x" << std::hex << status
            << ")";
    throw std::runtime_error(message.str());
  }
}

}  // namespace

OffscreenFramebuffer::OffscreenFramebuffer(int width_px, int height_px, int samples,
                                           bool sampled_image)
    : width_px_(width_px),
      height_px_(height_px),
      sampled_image_(sampled_image),
      bottom_up_(static_cast<std::size_t>(width_px) * static_cast<std::size_t>(height_px) * 3) {
  // OpenGL's 0 samples is a plain renderbuffer; 1 could give a multisampled one.
  const GLsizei gl_samples = samples > 1 ? samples : 0;
  if (sampled_image && gl_samples != 0) {
    throw std::invalid_argument("a sampled framebuffer image (FXAA) cannot be multisampled");
  }
  if (sampled_image) {
    gl::BindTexture(GL_TEXTURE_2D, image_.get());
    gl::TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width_px, height_px, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                   nullptr);
    // FXAA samples between pixels; at the border it repeats the edge.
    gl::TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    gl::TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    gl::TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    gl::TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    gl::BindTexture(GL_TEXTURE_2D, 0);
  } else {
    gl::BindRenderbuffer(GL_RENDERBUFFER, colour_.get());
    gl::RenderbufferStorageMultisample(GL_RENDERBUFFER, gl_samples, GL_RGBA8, width_px, height_px);
  }
  gl::BindRenderbuffer(GL_RENDERBUFFER, depth_.get());
  gl::RenderbufferStorageMultisample(GL_RENDERBUFFER, gl_samples, GL_DEPTH_COMPONENT24, width_px,
                                     height_px);
  gl::BindFramebuffer(GL_FRAMEBUFFER, draw_.get());
  if (sampled_image) {
    gl::FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, image_.get(), 0);
  } else {
    gl::FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                                colour_.get());
  }
  gl::FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_.get());
  requireComplete(GL_FRAMEBUFFER, "drawing");

  gl::BindRenderbuffer(GL_RENDERBUFFER, resolved_colour_.get());
  gl::RenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width_px, height_px);
  gl::BindFramebuffer(GL_FRAMEBUFFER, resolved_.get());
  gl::FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                              resolved_colour_.get());
  requireComplete(GL_FRAMEBUFFER, "resolve");
}

void OffscreenFramebuffer::bindForDrawing() const {
  gl::BindFramebuffer(GL_FRAMEBUFFER, draw_.get());
  gl::Viewport(0, 0, width_px_, height_px_);
}

void OffscreenFramebuffer::bindResolvedForDrawing() const {
  gl::BindFramebuffer(GL_FRAMEBUFFER, resolved_.get());
  gl::Viewport(0, 0, width_px_, height_px_);
}

void OffscreenFramebuffer::resolve() {
  gl::BindFramebuffer(GL_READ_FRAMEBUFFER, draw_.get());
  gl::BindFramebuffer(GL_DRAW_FRAMEBUFFER, resolved_.get());
  gl::BlitFramebuffer(0, 0, width_px_, height_px_, 0, 0, width_px_, height_px_, GL_COLOR_BUFFER_BIT,
                      GL_NEAREST);
}

void OffscreenFramebuffer::readRgbTopDown(std::vector<std::uint8_t>& rgb) {
  gl::BindFramebuffer(GL_READ_FRAMEBUFFER, resolved_.get());
  // Rows of 3-byte pixels are not 4-byte aligned for every width.
  gl::PixelStorei(GL_PACK_ALIGNMENT, 1);
  gl::ReadPixels(0, 0, width_px_, height_px_, GL_RGB, GL_UNSIGNED_BYTE, bottom_up_.data());

  const std::size_t row_bytes = static_cast<std::size_t>(width_px_) * 3;
  rgb.resize(bottom_up_.size());
  for (int row = 0; row < height_px_; ++row) {
    const auto source = bottom_up_.begin() + static_cast<std::ptrdiff_t>(row * row_bytes);
    const auto target =
        rgb.begin() + static_cast<std::ptrdiff_t>((height_px_ - 1 - row) * row_bytes);
    std::copy(source, source + static_cast<std::ptrdiff_t>(row_bytes), target);
  }
}

}  // namespace rowsim::render
