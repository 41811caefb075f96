// The image the renderer draws into: a colour and depth framebuffer object,
// multisampled when asked, resolved into a single-sample one for readback;
// or, for FXAA, single-sample with its colour in a texture that the FXAA
// pass samples while drawing into the single-sample one.
#pragma once

#include <cstdint>
#include <vector>

#include "render/drawing/gl/gl_names.hpp"

namespace rowsim::render {

class OffscreenFramebuffer {
 public:
  // samples: 1 for none, else up to GL_MAX_SAMPLES (checked by the caller).
  // sampled_image: the drawing target's colour is a texture (image()), for
  // a pass that samples it; needs samples == 1. Throws std::invalid_argument
  // for both, std::runtime_error if the framebuffer is incomplete. The
  // owning context must be current.
  OffscreenFramebuffer(int width_px, int height_px, int samples, bool sampled_image);

  // Binds the drawing target and sets the viewport to the whole image.
  void bindForDrawing() const;
  // Binds the single-sample target, for a pass that samples image().
  void bindResolvedForDrawing() const;
  // The drawing target's colour texture (sampled_image only, else 0).
  GLuint image() const { return sampled_image_ ? image_.get() : 0; }

  // Copies the drawing target into the single-sample one, averaging its
  // samples (a plain copy without multisampling).
  void resolve();
  // Reads the single-sample image into `rgb`: 3 bytes a pixel, rows
  // top-down (OpenGL's are bottom-up).
  void readRgbTopDown(std::vector<std::uint8_t>& rgb);

 private:
  int width_px_;
  int height_px_;
  bool sampled_image_;
  GlRenderbuffer colour_;  // the drawing target's colour, unless sampled_image_
  GlTexture image_;        // the drawing target's colour when sampled_image_
  GlRenderbuffer depth_;
  GlFramebuffer draw_;  // multisampled when samples > 1
  GlRenderbuffer resolved_colour_;
  GlFramebuffer resolved_;
  std::vector<std::uint8_t> bottom_up_;  // readback scratch, 3 bytes a pixel
};

}  // namespace rowsim::render
