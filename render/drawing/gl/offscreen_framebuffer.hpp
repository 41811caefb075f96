// The image the renderer draws into: a colour and depth framebuffer object,
// multisampled when asked, resolved into a single-sample one for readback.
#pragma once

#include <cstdint>
#include <vector>

#include "render/drawing/gl/gl_names.hpp"

namespace rowsim::render {

class OffscreenFramebuffer {
 public:
  // samples: 1 for none, else up to GL_MAX_SAMPLES (checked by the caller).
  // Throws std::runtime_error if the framebuffer is incomplete. The owning
  // context must be current.
  OffscreenFramebuffer(int width_px, int height_px, int samples);

  // Binds the drawing target and sets the viewport to the whole image.
  void bindForDrawing() const;

  // Resolves the samples and reads the image into `rgb`: 3 bytes a pixel,
  // rows top-down (OpenGL's are bottom-up).
  void readRgbTopDown(std::vector<std::uint8_t>& rgb);

 private:
  int width_px_;
  int height_px_;
  GlRenderbuffer colour_;
  GlRenderbuffer depth_;
  GlFramebuffer draw_;  // multisampled when samples > 1
  GlRenderbuffer resolved_colour_;
  GlFramebuffer resolved_;
  std::vector<std::uint8_t> bottom_up_;  // readback scratch, 3 bytes a pixel
};

}  // namespace rowsim::render
