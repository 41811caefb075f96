#include "render/drawing/gl/camera_matrices.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace rowsim::render {
namespace {

// Single-precision matrix products of metre-scale values.
constexpr float kTolerance = 1e-5f;
constexpr float kPi = 3.14159265358979f;

Eigen::Vector4f transform(const Eigen::Matrix4f& m, const Eigen::Vector3f& p) {
  return m * p.homogeneous();
}

Camera obliqueCamera() {
  Camera camera;
  camera.eye_W = {1.0f, 2.0f, 3.0f};
  camera.target_W = {4.0f, 2.0f, 3.0f};  // looking along world +x
  camera.up_W = {0.0f, 0.0f, 2.0f};      // not unit on purpose
  camera.fov_y_deg = 60.0f;
  camera.near_m = 0.5f;
  camera.far_m = 50.0f;
  return camera;
}

TEST(ViewFromWorld, PutsTheEyeAtTheOriginLookingDownMinusZ) {
  const Camera camera = obliqueCamera();
  const Eigen::Matrix4f X_VW = viewFromWorld(camera);
  EXPECT_TRUE(transform(X_VW, camera.eye_W).head<3>().isZero(kTolerance));
  const Eigen::Vector4f target_V = transform(X_VW, camera.target_W);
  EXPECT_TRUE(target_V.head<3>().isApprox(Eigen::Vector3f(0.0f, 0.0f, -3.0f), kTolerance));
}

TEST(ViewFromWorld, MapsUpToImageUpAndKeepsAHandedRotation) {
  const Camera camera = obliqueCamera();
  const Eigen::Matrix4f X_VW = viewFromWorld(camera);
  // Looking along +x with z up, world +z is image up and world -y image right.
  const Eigen::Vector4f above_V = transform(X_VW, camera.eye_W + Eigen::Vector3f::UnitZ());
  const Eigen::Vector4f right_V = transform(X_VW, camera.eye_W - Eigen::Vector3f::UnitY());
  EXPECT_TRUE(above_V.head<3>().isApprox(Eigen::Vector3f::UnitY(), kTolerance));
  EXPECT_TRUE(right_V.head<3>().isApprox(Eigen::Vector3f::UnitX(), kTolerance));
  const Eigen::Matrix3f R_VW = X_VW.topLeftCorner<3, 3>();
  EXPECT_NEAR(R_VW.determinant(), 1.0f, kTolerance);
}

TEST(ClipFromView, MapsNearFarAndFieldOfViewEdgesToTheUnitCube) {
  const Camera camera = obliqueCamera();
  const float aspect = 2.0f;
  const Eigen::Matrix4f P = clipFromView(camera, aspect);
  const auto ndc = [&](const Eigen::Vector3f& p_V) {
    const Eigen::Vector4f clip = transform(P, p_V);
    return Eigen::Vector3f(clip.head<3>() / clip.w());
  };
  EXPECT_NEAR(ndc({0.0f, 0.0f, -camera.near_m}).z(), -1.0f, kTolerance);
  EXPECT_NEAR(ndc({0.0f, 0.0f, -camera.far_m}).z(), 1.0f, kTolerance);
  const float depth_m = 7.0f;
  const float half_height_m = depth_m * std::tan(0.5f * camera.fov_y_deg * kPi / 180.0f);
  EXPECT_NEAR(ndc({0.0f, half_height_m, -depth_m}).y(), 1.0f, kTolerance);
  EXPECT_NEAR(ndc({aspect * half_height_m, 0.0f, -depth_m}).x(), 1.0f, kTolerance);
}

TEST(ValidateCamera, AcceptsAnOrdinaryCamera) { EXPECT_NO_THROW(validateCamera(obliqueCamera())); }

TEST(ValidateCamera, RejectsEachBadField) {
  const auto expectRejected = [](auto change) {
    Camera camera = obliqueCamera();
    change(camera);
    EXPECT_THROW(validateCamera(camera), std::invalid_argument);
  };
  expectRejected([](Camera& c) { c.fov_y_deg = 0.0f; });
  expectRejected([](Camera& c) { c.fov_y_deg = 180.0f; });
  expectRejected([](Camera& c) { c.near_m = 0.0f; });
  expectRejected([](Camera& c) { c.far_m = c.near_m; });
  expectRejected([](Camera& c) { c.target_W = c.eye_W; });
  expectRejected([](Camera& c) { c.up_W = Eigen::Vector3f::UnitX(); });  // along the line of sight
  expectRejected([](Camera& c) { c.up_W = Eigen::Vector3f::Zero(); });
  expectRejected([](Camera& c) { c.eye_W.x() = std::nanf(""); });
}

}  // namespace
}  // namespace rowsim::render
