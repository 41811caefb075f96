#include "render/drawing/gl/shader_sources.hpp"

namespace rowsim::render {
namespace {

constexpr const char* kVersion = "#version 330 core\n";

// The same sRGB transfer function as linearToSrgb() in colour.cpp, so the
// background (cleared on the CPU side) and shaded pixels are encoded alike.
constexpr const char* kLinearToSrgb = R"(
vec3 linearToSrgb(vec3 linear) {
  vec3 c = clamp(linear, 0.0, 1.0);
  vec3 low = 12.92 * c;
  vec3 high = 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055;
  return mix(high, low, vec3(lessThanEqual(c, vec3(0.0031308))));
}
)";

}  // namespace

std::string meshVertexShaderSource() {
  return std::string(kVersion) + R"(
layout(location = 0) in vec3 a_position_M;  // mesh frame [m]
layout(location = 1) in vec3 a_normal_M;    // mesh frame, unit
uniform mat4 u_X_WM;          // pose of the mesh in the world (rotation and translation only)
uniform mat4 u_clip_from_world;
out vec3 v_normal_W;
void main() {
  // X_WM is an isometry, so its rotation part also carries normals.
  v_normal_W = mat3(u_X_WM) * a_normal_M;
  gl_Position = u_clip_from_world * (u_X_WM * vec4(a_position_M, 1.0));
}
)";
}

std::string meshFragmentShaderSource() {
  return std::string(kVersion) + kLinearToSrgb + R"(
in vec3 v_normal_W;
uniform vec3 u_albedo;             // linear
uniform vec3 u_sun_direction_W;    // unit, towards the sun
uniform vec3 u_sun;                // linear irradiance facing the sun
uniform vec3 u_ambient_sky;        // linear ambient facing +z
uniform vec3 u_ambient_ground;     // linear ambient facing -z
out vec4 frag_colour;
void main() {
  vec3 n = normalize(v_normal_W);
  // A face seen from behind (a one-sided leaf, terrain seen from below) is
  // lit as the side the camera sees.
  if (!gl_FrontFacing) {
    n = -n;
  }
  vec3 ambient = mix(u_ambient_ground, u_ambient_sky, 0.5 + 0.5 * n.z);
  vec3 direct = u_sun * max(dot(n, u_sun_direction_W), 0.0);
  frag_colour = vec4(linearToSrgb(u_albedo * (ambient + direct)), 1.0);
}
)";
}

std::string overlayVertexShaderSource() {
  return std::string(kVersion) + R"(
layout(location = 0) in vec3 a_position_W;  // world frame [m]
layout(location = 1) in vec3 a_colour;      // linear
uniform mat4 u_view_from_world;
uniform mat4 u_clip_from_view;
uniform float u_half_size_px;                 // half the line width or dot diameter [px]
uniform float u_depth_pull_px;                // move towards the eye by this [px at the point's depth]
uniform float u_metres_per_px_at_unit_depth;  // 2 tan(fov_y / 2) / image height [m/px per m]
out vec3 v_colour;
void main() {
  vec4 p_V = u_view_from_world * vec4(a_position_W, 1.0);
  // Move the point towards the eye (along its line of sight, so it stays on
  // the same pixel) so that a marker on the surface it marks is drawn whole
  // instead of half buried in it; anything well in front still hides it.
  float distance_m = length(p_V.xyz);
  float pull_m = u_depth_pull_px * u_metres_per_px_at_unit_depth * max(-p_V.z, 0.0);
  if (distance_m > 0.0) {
    p_V.xyz *= 1.0 - pull_m / distance_m;
  }
  gl_Position = u_clip_from_view * p_V;
  gl_PointSize = 2.0 * u_half_size_px;
  v_colour = a_colour;
}
)";
}

std::string overlayFragmentShaderSource() {
  return std::string(kVersion) + kLinearToSrgb + R"(
in vec3 v_colour;
uniform bool u_round_dot;       // true for markers (point sprites)
uniform float u_half_size_px;   // the dot's radius [px]
out vec4 frag_colour;
void main() {
  float coverage = 1.0;
  if (u_round_dot) {
    // Pixels inside the rim of the dot; the last pixel fades out, and
    // alpha-to-coverage turns that into an anti-aliased edge.
    float radius = length(2.0 * gl_PointCoord - 1.0);
    coverage = clamp((1.0 - radius) * u_half_size_px, 0.0, 1.0);
    if (coverage <= 0.0) {
      discard;
    }
  }
  frag_colour = vec4(linearToSrgb(v_colour), coverage);
}
)";
}

std::string fxaaVertexShaderSource() {
  return std::string(kVersion) + R"(
out vec2 v_uv;  // image coordinates, 0..1
void main() {
  // Vertices (-1, -1), (3, -1), (-1, 3): one triangle covering the image.
  vec2 p = vec2(float((gl_VertexID & 1) << 2) - 1.0, float((gl_VertexID & 2) << 1) - 1.0);
  v_uv = 0.5 * p + 0.5;
  gl_Position = vec4(p, 0.0, 1.0);
}
)";
}

std::string fxaaFragmentShaderSource() {
  return std::string(kVersion) + R"(
in vec2 v_uv;
uniform sampler2D u_image;   // sRGB-encoded, as the other programs write it
uniform vec2 u_texel_size;   // one pixel in image coordinates
out vec4 frag_colour;
// How far along an edge the blend reaches [px]; the floor and share of the
// local luma that keep the gradient direction stable in dark areas.
const float kSpanMax_px = 8.0;
const float kReduceMin = 1.0 / 128.0;
const float kReduceShare = 1.0 / 8.0;
// A pixel whose neighbourhood's luma range is below both of these is no
// edge and is left as it is: most of the image, for the price of 5 reads.
const float kEdgeMin = 1.0 / 16.0;
const float kEdgeShare = 1.0 / 8.0;
float luma(vec3 c) { return dot(c, vec3(0.299, 0.587, 0.114)); }
vec3 at(vec2 uv) { return texture(u_image, uv).rgb; }
vec3 pixel(ivec2 p) { return texelFetch(u_image, clamp(p, ivec2(0), textureSize(u_image, 0) - 1), 0).rgb; }
void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  vec3 centre = texelFetch(u_image, p, 0).rgb;
  float l_nw = luma(pixel(p + ivec2(-1, 1)));
  float l_ne = luma(pixel(p + ivec2(1, 1)));
  float l_sw = luma(pixel(p + ivec2(-1, -1)));
  float l_se = luma(pixel(p + ivec2(1, -1)));
  float l_m = luma(centre);
  float l_min = min(l_m, min(min(l_nw, l_ne), min(l_sw, l_se)));
  float l_max = max(l_m, max(max(l_nw, l_ne), max(l_sw, l_se)));
  if (l_max - l_min < max(kEdgeMin, l_max * kEdgeShare)) {
    frag_colour = vec4(centre, 1.0);
    return;
  }
  // The luma gradient's normal: the direction along the edge.
  vec2 along = vec2(-((l_nw + l_ne) - (l_sw + l_se)), (l_nw + l_sw) - (l_ne + l_se));
  float reduce = max((l_nw + l_ne + l_sw + l_se) * 0.25 * kReduceShare, kReduceMin);
  float scale = 1.0 / (min(abs(along.x), abs(along.y)) + reduce);
  along = clamp(along * scale, vec2(-kSpanMax_px), vec2(kSpanMax_px)) * u_texel_size;
  // Two taps close to the pixel, and two more at the span's ends (linear
  // filtering blends neighbours).
  vec3 near = 0.5 * (at(v_uv + along * (1.0 / 3.0 - 0.5)) + at(v_uv + along * (2.0 / 3.0 - 0.5)));
  vec3 wide = 0.5 * near + 0.25 * (at(v_uv - 0.5 * along) + at(v_uv + 0.5 * along));
  // A wide blend that leaves the neighbourhood's range crossed another edge.
  float l_wide = luma(wide);
  frag_colour = vec4((l_wide < l_min || l_wide > l_max) ? near : wide, 1.0);
}
)";
}

}  // namespace rowsim::render
