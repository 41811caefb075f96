// Renders lit meshes, lines and markers into an offscreen image with OSMesa
// (software OpenGL, no display or GPU needed) and reads the pixels back.
//
// One renderer owns one OpenGL context; it makes that context current at
// each call, so several renderers can share a thread. Calls on one renderer
// must not overlap.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "render/drawing/gl/mesh_data.hpp"
#include "render/drawing/gl/scene_types.hpp"

namespace rowsim::render {

// How a frame's edges are smoothed.
enum class AntiAliasing {
  kMultisample,  // 4 samples per pixel, resolved by averaging
  kFxaa,         // one sample per pixel, then an FXAA pass over the image
};

// Where the last frame's wall time went [s].
struct FrameTimes {
  double draw_s = 0;       // clearing, draw calls and llvmpipe's rasterisation (to glFinish)
  double antialias_s = 0;  // the multisample resolve, or the FXAA pass
  double readback_s = 0;   // glReadPixels and the row flip
  // Triangles drawn, lines and markers not counted.
  long triangles = 0;
};

class OffscreenRenderer {
 public:
  static constexpr int kMinSize_px = 16;
  static constexpr int kMaxSize_px = 8192;

  // msaa_samples: samples per pixel for anti-aliasing (1 = none; the
  // default 4 keeps thin leaves and lines from flickering between frames,
  // at about 3-4 times the cost of a frame without, on llvmpipe).
  // Throws std::invalid_argument for a size outside kMinSize_px..kMaxSize_px
  // or a sample count outside 1..GL_MAX_SAMPLES (4 with llvmpipe), and
  // std::runtime_error if no OpenGL context can be made.
  OffscreenRenderer(int width_px, int height_px, int msaa_samples = 4);
  // kMultisample is the constructor above with 4 samples; kFxaa draws one
  // sample per pixel and makes a pass over the image, about a third of 4x
  // multisampling's cost on llvmpipe (docs/performance.md).
  OffscreenRenderer(int width_px, int height_px, AntiAliasing anti_aliasing);
  ~OffscreenRenderer();
  OffscreenRenderer(OffscreenRenderer&&) noexcept;
  OffscreenRenderer& operator=(OffscreenRenderer&&) noexcept;

  // Uploads a mesh as static GPU data. Throws std::invalid_argument (see
  // validateMeshData) for a malformed mesh.
  MeshId uploadMesh(const MeshData& mesh);

  // Replaces an uploaded mesh, for meshes that change (a moving terrain
  // window). Throws std::invalid_argument for an unknown id or a malformed mesh.
  void replaceMesh(MeshId id, const MeshData& mesh);

  // Line width and marker size for the next frames. Throws
  // std::invalid_argument for sizes below 1 px or above what OpenGL draws.
  void setOverlayStyle(const OverlayStyle& style);

  // Draws one frame and reads it back (see rgb()). Lines and markers are
  // unlit and depth-tested after a move towards the eye by three of their
  // own half sizes, so that a hit marker on a surface seen at a grazing
  // angle is drawn whole. Throws std::invalid_argument for an unknown mesh
  // id, a non-finite pose or point, or an invalid camera (validateCamera) or
  // sun direction; std::runtime_error if OpenGL reports an error.
  void render(const std::vector<DrawItem>& items, const std::vector<LineSegment>& lines,
              const std::vector<Marker>& markers, const Camera& camera, const Lighting& lighting);

  // How long the last render() took, stage by stage.
  const FrameTimes& lastFrameTimes() const;

  // The last frame: sRGB, 3 bytes a pixel, rows top-down, width() * height()
  // pixels; all zero before the first render().
  const std::vector<std::uint8_t>& rgb() const;
  int width() const;
  int height() const;

 private:
  // msaa_samples, and an FXAA pass (which needs msaa_samples == 1).
  OffscreenRenderer(int width_px, int height_px, int msaa_samples, bool fxaa);

  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rowsim::render
