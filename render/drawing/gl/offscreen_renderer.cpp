#include "render/drawing/gl/offscreen_renderer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "render/drawing/gl/camera_matrices.hpp"
#include "render/drawing/gl/gpu_mesh.hpp"
#include "render/drawing/gl/offscreen_framebuffer.hpp"
#include "render/drawing/gl/osmesa_context.hpp"
#include "render/drawing/gl/overlay_vertices.hpp"
#include "render/drawing/gl/shader_program.hpp"
#include "render/drawing/gl/shader_sources.hpp"
#include "sim/core/units.hpp"

namespace rowsim::render {
namespace {

// Overlays are moved towards the eye by this many of their own half sizes
// before the depth test. A dot of radius r lying on a surface seen at a
// grazing angle a is overlapped by surface up to r / tan(a) nearer than its
// centre; 3 radii keep dots whole down to a = 18 deg. The price: a dot
// shows through what lies less than 3 radii (in world size) in front of it.
constexpr float kDepthPullHalfSizes = 3.0f;

void validateSize(int width_px, int height_px) {
  const auto inRange = [](int size) {
    return size >= OffscreenRenderer::kMinSize_px && size <= OffscreenRenderer::kMaxSize_px;
  };
  if (!inRange(width_px) || !inRange(height_px)) {
    throw std::invalid_argument(
        "OffscreenRenderer size " + std::to_string(width_px) + "x" + std::to_string(height_px) +
        " px is out of range; expected " + std::to_string(OffscreenRenderer::kMinSize_px) + ".." +
        std::to_string(OffscreenRenderer::kMaxSize_px) + " px for each side");
  }
}

void validateSamples(int msaa_samples) {
  GLint max_samples = 0;
  gl::GetIntegerv(GL_MAX_SAMPLES, &max_samples);
  if (msaa_samples < 1 || msaa_samples > max_samples) {
    throw std::invalid_argument("OffscreenRenderer msaa_samples is " +
                                std::to_string(msaa_samples) + "; expected 1 (none) to " +
                                std::to_string(max_samples) + " (this OpenGL's GL_MAX_SAMPLES)");
  }
}

// The widest line / largest point OpenGL draws [px]. Multisampled lines
// follow the smooth range, single-sampled ones the aliased range.
float maxLineWidth_px() {
  GLfloat aliased[2] = {1.0f, 1.0f};
  GLfloat smooth[2] = {1.0f, 1.0f};
  gl::GetFloatv(GL_ALIASED_LINE_WIDTH_RANGE, aliased);
  gl::GetFloatv(GL_SMOOTH_LINE_WIDTH_RANGE, smooth);
  return std::min(aliased[1], smooth[1]);
}

float maxPointSize_px() {
  GLfloat range[2] = {1.0f, 1.0f};
  gl::GetFloatv(GL_POINT_SIZE_RANGE, range);
  return range[1];
}

void validateLighting(const Lighting& lighting) {
  if (!lighting.sun_direction_W.allFinite() || lighting.sun_direction_W.norm() == 0.0f) {
    throw std::invalid_argument(
        "Lighting sun_direction_W must be a finite, non-zero direction (towards the sun)");
  }
}

void validateScene(const std::vector<DrawItem>& items, std::size_t mesh_count,
                   const std::vector<LineSegment>& lines, const std::vector<Marker>& markers) {
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (items[i].mesh >= mesh_count) {
      throw std::invalid_argument("DrawItem " + std::to_string(i) + " refers to mesh " +
                                  std::to_string(items[i].mesh) + "; only " +
                                  std::to_string(mesh_count) + " meshes are uploaded");
    }
    if (!items[i].X_WM.matrix().allFinite()) {
      throw std::invalid_argument("DrawItem " + std::to_string(i) + " has a non-finite pose X_WM");
    }
  }
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (!lines[i].a_W.allFinite() || !lines[i].b_W.allFinite()) {
      throw std::invalid_argument("LineSegment " + std::to_string(i) +
                                  " has a non-finite end point");
    }
  }
  for (std::size_t i = 0; i < markers.size(); ++i) {
    if (!markers[i].p_W.allFinite()) {
      throw std::invalid_argument("Marker " + std::to_string(i) + " has a non-finite position");
    }
  }
}

void setUniform(GLint location, const Rgb& colour) {
  gl::Uniform3f(location, colour.r, colour.g, colour.b);
}

void setUniform(GLint location, const Eigen::Vector3f& v) {
  gl::Uniform3f(location, v.x(), v.y(), v.z());
}

void setUniform(GLint location, const Eigen::Matrix4f& m) {
  // Eigen stores column-major, as OpenGL expects without transposition.
  gl::UniformMatrix4fv(location, 1, GL_FALSE, m.data());
}

void throwOnGlError(const char* during) {
  const GLenum error = gl::GetError();
  if (error != GL_NO_ERROR) {
    std::ostringstream message;
    message << "OpenGL error 0x" << std::hex << error << " during " << during;
    throw std::runtime_error(message.str());
  }
}

}  // namespace

// Members are destroyed in reverse order: every GL object before the context.
struct OffscreenRenderer::Impl {
  Impl(int width, int height, int msaa_samples, bool fxaa_pass)
      : width_px(width),
        height_px(height),
        fxaa(fxaa_pass),
        framebuffer(makeFramebuffer(msaa_samples)) {
    // Lines and dots are drawn after the meshes and must be hidden by what is
    // nearer, so one depth test serves all.
    gl::Enable(GL_DEPTH_TEST);
    gl::Enable(GL_PROGRAM_POINT_SIZE);
    max_line_width_px = maxLineWidth_px();
    max_point_size_px = maxPointSize_px();
    throwOnGlError("renderer setup");
  }

  ~Impl() {
    // The GL objects below are deleted in the context they belong to, which
    // need not be the current one when several renderers share a thread.
    // A failure here leaves them to OSMesaDestroyContext, which frees all.
    try {
      context.makeCurrent();
    } catch (const std::runtime_error&) {
    }
  }

  OffscreenFramebuffer makeFramebuffer(int msaa_samples) {
    validateSamples(msaa_samples);
    return OffscreenFramebuffer(width_px, height_px, msaa_samples, fxaa);
  }

  GpuMesh& mesh(MeshId id) {
    if (id >= meshes.size()) {
      throw std::invalid_argument("MeshId " + std::to_string(id) + " is unknown; only " +
                                  std::to_string(meshes.size()) + " meshes are uploaded");
    }
    return meshes[id];
  }

  void drawMeshes(const std::vector<DrawItem>& items, const Eigen::Matrix4f& clip_from_world,
                  const Lighting& lighting) {
    mesh_program.use();
    setUniform(mesh_program.uniform("u_clip_from_world"), clip_from_world);
    setUniform(mesh_program.uniform("u_sun_direction_W"),
               Eigen::Vector3f(lighting.sun_direction_W.normalized()));
    setUniform(mesh_program.uniform("u_sun"), lighting.sun);
    setUniform(mesh_program.uniform("u_ambient_sky"), lighting.ambient_sky);
    setUniform(mesh_program.uniform("u_ambient_ground"), lighting.ambient_ground);
    const GLint pose = mesh_program.uniform("u_X_WM");
    const GLint albedo = mesh_program.uniform("u_albedo");
    for (const DrawItem& item : items) {
      setUniform(pose, Eigen::Matrix4f(item.X_WM.matrix()));
      setUniform(albedo, item.colour);
      meshes[item.mesh].draw();
    }
  }

  void drawOverlays(const std::vector<LineSegment>& lines, const std::vector<Marker>& markers,
                    const Camera& camera, const Eigen::Matrix4f& view_from_world,
                    const Eigen::Matrix4f& clip_from_view) {
    overlay_program.use();
    setUniform(overlay_program.uniform("u_view_from_world"), view_from_world);
    setUniform(overlay_program.uniform("u_clip_from_view"), clip_from_view);
    const float metres_per_px_at_unit_depth =
        2.0f * std::tan(0.5f * camera.fov_y_deg * kPiF / 180.0f) / static_cast<float>(height_px);
    gl::Uniform1f(overlay_program.uniform("u_metres_per_px_at_unit_depth"),
                  metres_per_px_at_unit_depth);
    const GLint half_size = overlay_program.uniform("u_half_size_px");
    const GLint depth_pull = overlay_program.uniform("u_depth_pull_px");
    const GLint round_dot = overlay_program.uniform("u_round_dot");

    line_vertices.clear();
    for (const LineSegment& line : lines) {
      line_vertices.add(line.a_W, line.colour);
      line_vertices.add(line.b_W, line.colour);
    }
    gl::Uniform1f(half_size, 0.5f * style.line_width_px);
    gl::Uniform1f(depth_pull, kDepthPullHalfSizes * 0.5f * style.line_width_px);
    gl::Uniform1i(round_dot, GL_FALSE);
    gl::LineWidth(style.line_width_px);
    line_vertices.draw(GL_LINES);

    marker_vertices.clear();
    for (const Marker& marker : markers) {
      marker_vertices.add(marker.p_W, marker.colour);
    }
    gl::Uniform1f(half_size, 0.5f * style.marker_diameter_px);
    gl::Uniform1f(depth_pull, kDepthPullHalfSizes * 0.5f * style.marker_diameter_px);
    gl::Uniform1i(round_dot, GL_TRUE);
    // The dot's fading rim (its alpha) becomes partial sample coverage.
    gl::Enable(GL_SAMPLE_ALPHA_TO_COVERAGE);
    marker_vertices.draw(GL_POINTS);
    gl::Disable(GL_SAMPLE_ALPHA_TO_COVERAGE);
  }

  // The FXAA pass over the finished image (fxaa only).
  void applyFxaa() {
    framebuffer.bindResolvedForDrawing();
    gl::Disable(GL_DEPTH_TEST);
    fxaa_program.use();
    gl::ActiveTexture(GL_TEXTURE0);
    gl::BindTexture(GL_TEXTURE_2D, framebuffer.image());
    gl::Uniform1i(fxaa_program.uniform("u_image"), 0);
    gl::Uniform2f(fxaa_program.uniform("u_texel_size"), 1.0f / static_cast<float>(width_px),
                  1.0f / static_cast<float>(height_px));
    gl::BindVertexArray(fxaa_vertex_array.get());
    gl::DrawArrays(GL_TRIANGLES, 0, 3);
    gl::BindVertexArray(0);
    gl::BindTexture(GL_TEXTURE_2D, 0);
    gl::Enable(GL_DEPTH_TEST);
  }

  int width_px;
  int height_px;
  bool fxaa;
  OsMesaContext context;  // current from here on, for the members below
  OffscreenFramebuffer framebuffer;
  ShaderProgram mesh_program{"mesh", meshVertexShaderSource(), meshFragmentShaderSource()};
  ShaderProgram overlay_program{"overlay", overlayVertexShaderSource(),
                                overlayFragmentShaderSource()};
  ShaderProgram fxaa_program{"fxaa", fxaaVertexShaderSource(), fxaaFragmentShaderSource()};
  GlVertexArray fxaa_vertex_array;  // none of its attributes is used; core GL needs one bound
  OverlayVertices line_vertices;
  OverlayVertices marker_vertices;
  std::vector<GpuMesh> meshes;  // indexed by MeshId
  OverlayStyle style;
  float max_line_width_px = 1.0f;
  float max_point_size_px = 1.0f;
  std::vector<std::uint8_t> rgb;
  FrameTimes times;
};

OffscreenRenderer::OffscreenRenderer(int width_px, int height_px, int msaa_samples)
    : OffscreenRenderer(width_px, height_px, msaa_samples, false) {}

OffscreenRenderer::OffscreenRenderer(int width_px, int height_px, AntiAliasing anti_aliasing)
    : OffscreenRenderer(width_px, height_px, anti_aliasing == AntiAliasing::kFxaa ? 1 : 4,
                        anti_aliasing == AntiAliasing::kFxaa) {}

OffscreenRenderer::OffscreenRenderer(int width_px, int height_px, int msaa_samples, bool fxaa) {
  validateSize(width_px, height_px);
  impl_ = std::make_unique<Impl>(width_px, height_px, msaa_samples, fxaa);
  impl_->rgb.assign(static_cast<std::size_t>(width_px) * static_cast<std::size_t>(height_px) * 3,
                    0);
}

OffscreenRenderer::~OffscreenRenderer() = default;
OffscreenRenderer::OffscreenRenderer(OffscreenRenderer&&) noexcept = default;
OffscreenRenderer& OffscreenRenderer::operator=(OffscreenRenderer&&) noexcept = default;

MeshId OffscreenRenderer::uploadMesh(const MeshData& mesh) {
  impl_->context.makeCurrent();
  impl_->meshes.emplace_back(mesh);
  throwOnGlError("mesh upload");
  return static_cast<MeshId>(impl_->meshes.size() - 1);
}

void OffscreenRenderer::replaceMesh(MeshId id, const MeshData& mesh) {
  impl_->context.makeCurrent();
  impl_->mesh(id).replace(mesh);
  throwOnGlError("mesh replacement");
}

void OffscreenRenderer::setOverlayStyle(const OverlayStyle& style) {
  if (!(style.line_width_px >= 1.0f && style.line_width_px <= impl_->max_line_width_px)) {
    throw std::invalid_argument("OverlayStyle line_width_px is " +
                                std::to_string(style.line_width_px) + "; expected 1.." +
                                std::to_string(impl_->max_line_width_px) + " px");
  }
  if (!(style.marker_diameter_px >= 1.0f && style.marker_diameter_px <= impl_->max_point_size_px)) {
    throw std::invalid_argument("OverlayStyle marker_diameter_px is " +
                                std::to_string(style.marker_diameter_px) + "; expected 1.." +
                                std::to_string(impl_->max_point_size_px) + " px");
  }
  impl_->style = style;
}

void OffscreenRenderer::render(const std::vector<DrawItem>& items,
                               const std::vector<LineSegment>& lines,
                               const std::vector<Marker>& markers, const Camera& camera,
                               const Lighting& lighting) {
  validateCamera(camera);
  validateLighting(lighting);
  validateScene(items, impl_->meshes.size(), lines, markers);
  impl_->context.makeCurrent();

  const Eigen::Matrix4f view_from_world = viewFromWorld(camera);
  const Eigen::Matrix4f clip_from_view = clipFromView(
      camera, static_cast<float>(impl_->width_px) / static_cast<float>(impl_->height_px));

  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  impl_->framebuffer.bindForDrawing();
  // Cleared to the background as the shaders would write it (sRGB).
  gl::ClearColor(linearToSrgb(lighting.background.r), linearToSrgb(lighting.background.g),
                 linearToSrgb(lighting.background.b), 1.0f);
  gl::Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  impl_->drawMeshes(items, clip_from_view * view_from_world, lighting);
  impl_->drawOverlays(lines, markers, camera, view_from_world, clip_from_view);
  // llvmpipe rasterises when the commands are flushed: wait for it here, so
  // that drawing and readback are timed apart (the readback would wait anyway).
  gl::Finish();
  const auto drawn = Clock::now();
  if (impl_->fxaa) {
    impl_->applyFxaa();
  } else {
    impl_->framebuffer.resolve();
  }
  gl::Finish();
  const auto smoothed = Clock::now();
  impl_->framebuffer.readRgbTopDown(impl_->rgb);
  throwOnGlError("render");
  impl_->times.draw_s = std::chrono::duration<double>(drawn - start).count();
  impl_->times.antialias_s = std::chrono::duration<double>(smoothed - drawn).count();
  impl_->times.readback_s = std::chrono::duration<double>(Clock::now() - smoothed).count();
  impl_->times.triangles = 0;
  for (const DrawItem& item : items)
    impl_->times.triangles += impl_->meshes[item.mesh].triangleCount();
}

const FrameTimes& OffscreenRenderer::lastFrameTimes() const { return impl_->times; }

const std::vector<std::uint8_t>& OffscreenRenderer::rgb() const { return impl_->rgb; }

int OffscreenRenderer::width() const { return impl_->width_px; }

int OffscreenRenderer::height() const { return impl_->height_px; }

}  // namespace rowsim::render
