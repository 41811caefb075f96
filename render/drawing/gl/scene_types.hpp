// What one frame shows: meshes placed in the world, overlay lines and
// markers, the camera and the light. Plain structs, generic (nothing here
// knows what a tractor is). World frame W: x forward along the row, y left,
// z up; metres.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>

#include "render/drawing/gl/colour.hpp"

namespace rowsim::render {

// A mesh uploaded to the renderer (OffscreenRenderer::uploadMesh).
using MeshId = std::uint32_t;

// One instance of an uploaded mesh.
struct DrawItem {
  MeshId mesh = 0;
  Eigen::Isometry3f X_WM = Eigen::Isometry3f::Identity();  // pose of mesh frame M in world W [m]
  Rgb colour;                                              // diffuse albedo, linear
};

// A straight line (e.g. a laser beam), drawn OverlayStyle::line_width_px wide.
struct LineSegment {
  Eigen::Vector3f a_W = Eigen::Vector3f::Zero();  // first end, world frame [m]
  Eigen::Vector3f b_W = Eigen::Vector3f::Zero();  // second end, world frame [m]
  Rgb colour;                                     // unlit, linear
};

// A point of interest (e.g. a laser hit), drawn as a round screen-space dot.
struct Marker {
  Eigen::Vector3f p_W = Eigen::Vector3f::Zero();  // world frame [m]
  Rgb colour;                                     // unlit, linear
};

// A perspective pinhole camera. The image's vertical axis is the projection
// of up_W; the horizontal field of view follows from the image's aspect.
struct Camera {
  // Centre of projection, world frame [m].
  Eigen::Vector3f eye_W = Eigen::Vector3f::Zero();
  // A point on the optical axis, world frame [m].
  Eigen::Vector3f target_W = Eigen::Vector3f::UnitX();
  // "Up" for the image, world frame; need not be unit or square to the axis.
  Eigen::Vector3f up_W = Eigen::Vector3f::UnitZ();
  float fov_y_deg = 45.0f;  // vertical field of view [deg], in (0, 180)
  float near_m = 0.05f;     // near clip distance [m], > 0
  float far_m = 200.0f;     // far clip distance [m], > near_m
};

// Sun plus a hemisphere sky: a surface facing up gets ambient_sky, one facing
// down ambient_ground, blended by the normal's z in between.
struct Lighting {
  // Towards the sun, world frame; normalised by the renderer. The default,
  // 40 deg above the horizon, brings out soil relief better than a high sun.
  Eigen::Vector3f sun_direction_W = Eigen::Vector3f(0.6f, 0.4f, 0.6f).normalized();
  Rgb sun{0.85f, 0.82f, 0.75f};             // irradiance of a surface facing the sun, linear
  Rgb ambient_sky{0.30f, 0.33f, 0.38f};     // ambient on a surface facing +z, linear
  Rgb ambient_ground{0.12f, 0.10f, 0.08f};  // ambient on a surface facing -z, linear
  Rgb background{0.55f, 0.70f, 0.90f};      // where nothing is drawn, linear
};

// How overlays are drawn; sizes are in image pixels, so pick them for the
// image size (the defaults suit 1280x720).
struct OverlayStyle {
  float line_width_px = 2.0f;       // width of LineSegments [px]
  float marker_diameter_px = 7.0f;  // diameter of Marker dots [px]
};

}  // namespace rowsim::render
