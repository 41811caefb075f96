#include "render/drawing/gl/offscreen_renderer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <set>
#include <stdexcept>
#include <vector>

#include "render/drawing/gl/grid_mesh.hpp"
#include "render/drawing/gl/primitive_meshes.hpp"
#include "render_test_support.hpp"

namespace rowsim::render {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Small images keep the tests fast; 160 x 120 px with a 40 deg vertical field of view.
constexpr int kWidth_px = 160;
constexpr int kHeight_px = 120;
constexpr float kFovY_deg = 40.0f;
// A point at lateral offset s [m] and depth d [m] lands s / d * kFocal_px from the centre.
const double kFocal_px = 0.5 * kHeight_px / std::tan(0.5 * kFovY_deg * kPi / 180.0);

// The GPU's single-precision sRGB curve and 8-bit rounding against the CPU
// reference: a shaded colour may differ by this many 8-bit levels.
constexpr int kShadingTolerance_levels = 2;
// A cleared colour is one conversion from float to 8 bits: at most one level off.
constexpr int kClearTolerance_levels = 1;

const Rgb kBackground{0.2f, 0.4f, 0.8f};
const Rgb kRed{1.0f, 0.0f, 0.0f};
const Rgb kGreen{0.0f, 1.0f, 0.0f};
const Rgb kWhite{1.0f, 1.0f, 1.0f};
const Rgb kYellow{1.0f, 1.0f, 0.0f};
const Rgb kMagenta{1.0f, 0.0f, 1.0f};
const Rgb kSoil{0.20f, 0.13f, 0.07f};  // a mid-brown soil, linear albedo
const Rgb kLeaf{0.06f, 0.28f, 0.04f};  // soybean leaves, linear albedo

// Sun straight overhead; a face up gets sky + sun = 0.9, a vertical face
// the mean of sky and ground (0.2) plus the sun's share.
Lighting testLighting() {
  Lighting lighting;
  lighting.sun_direction_W = Eigen::Vector3f::UnitZ();
  lighting.sun = {0.6f, 0.6f, 0.6f};
  lighting.ambient_sky = {0.3f, 0.3f, 0.3f};
  lighting.ambient_ground = {0.1f, 0.1f, 0.1f};
  lighting.background = kBackground;
  return lighting;
}

// The shading model the renderer promises (Lambert sun + hemisphere
// ambient), for the expected colour of a face with unit normal n_W.
Rgb shade(const Rgb& albedo, const Eigen::Vector3f& n_W, const Lighting& lighting) {
  const float sky_weight = 0.5f + 0.5f * n_W.z();
  const float lambert = std::max(0.0f, n_W.dot(lighting.sun_direction_W.normalized()));
  const auto channel = [&](float a, float sky, float ground, float sun) {
    return a * (ground + sky_weight * (sky - ground) + lambert * sun);
  };
  return {channel(albedo.r, lighting.ambient_sky.r, lighting.ambient_ground.r, lighting.sun.r),
          channel(albedo.g, lighting.ambient_sky.g, lighting.ambient_ground.g, lighting.sun.g),
          channel(albedo.b, lighting.ambient_sky.b, lighting.ambient_ground.b, lighting.sun.b)};
}

// Looking straight down from 5 m onto the origin, world +x towards the image
// top: world +x is image up, world +y image left.
constexpr float kTopDownHeight_m = 5.0f;
Camera topDownCamera(float height_m = kTopDownHeight_m) {
  Camera camera;
  camera.eye_W = {0.0f, 0.0f, height_m};
  camera.target_W = Eigen::Vector3f::Zero();
  camera.up_W = Eigen::Vector3f::UnitX();
  camera.fov_y_deg = kFovY_deg;
  camera.near_m = 0.1f;
  camera.far_m = 50.0f;
  return camera;
}

struct PixelIndex {
  int column;
  int row;
};

// The pixel the top-down camera sees world point (x, y, z) in.
PixelIndex topDownPixel(double x_m, double y_m, double z_m = 0.0, int width_px = kWidth_px,
                        int height_px = kHeight_px, double height_m = kTopDownHeight_m) {
  const double focal_px = 0.5 * height_px / std::tan(0.5 * kFovY_deg * kPi / 180.0);
  const double depth_m = height_m - z_m;
  return {static_cast<int>(std::floor(0.5 * width_px - focal_px * y_m / depth_m)),
          static_cast<int>(std::floor(0.5 * height_px - focal_px * x_m / depth_m))};
}

DrawItem placed(MeshId mesh, const Eigen::Vector3f& p_W, const Rgb& colour, float yaw_rad = 0.0f) {
  DrawItem item;
  item.mesh = mesh;
  item.X_WM = Eigen::Translation3f(p_W) * Eigen::AngleAxisf(yaw_rad, Eigen::Vector3f::UnitZ());
  item.colour = colour;
  return item;
}

// Closer to `a` than to `b` in every channel's sum.
bool closerTo(const Pixel& p, const Pixel& a, const Pixel& b) {
  int to_a = 0;
  int to_b = 0;
  for (std::size_t c = 0; c < 3; ++c) {
    to_a += std::abs(p[c] - a[c]);
    to_b += std::abs(p[c] - b[c]);
  }
  return to_a < to_b;
}

::testing::AssertionResult pixelNear(const Pixel& actual, const Pixel& expected,
                                     int tolerance_levels) {
  const int difference = maxChannelDifference(actual, expected);
  if (difference <= tolerance_levels) {
    return ::testing::AssertionSuccess();
  }
  return ::testing::AssertionFailure()
         << "pixel (" << actual[0] << ", " << actual[1] << ", " << actual[2] << ") is "
         << difference << " levels from (" << expected[0] << ", " << expected[1] << ", "
         << expected[2] << "); tolerance " << tolerance_levels;
}

TEST(OffscreenRenderer, RejectsSizesOutsideTheRange) {
  EXPECT_THROW(OffscreenRenderer(15, 100), std::invalid_argument);
  EXPECT_THROW(OffscreenRenderer(100, 15), std::invalid_argument);
  EXPECT_THROW(OffscreenRenderer(8193, 100), std::invalid_argument);
  EXPECT_THROW(OffscreenRenderer(100, 8193), std::invalid_argument);
  EXPECT_THROW(OffscreenRenderer(0, 0), std::invalid_argument);
  EXPECT_THROW(OffscreenRenderer(-64, 64), std::invalid_argument);
}

TEST(OffscreenRenderer, RejectsSampleCountsOutsideWhatOpenGlOffers) {
  EXPECT_THROW(OffscreenRenderer(64, 64, 0), std::invalid_argument);
  EXPECT_THROW(OffscreenRenderer(64, 64, 64), std::invalid_argument);
  EXPECT_NO_THROW(OffscreenRenderer(64, 64, 1));
}

TEST(OffscreenRenderer, StartsWithABlackFrameOfTheRightSize) {
  const OffscreenRenderer renderer(kWidth_px, kHeight_px);
  EXPECT_EQ(renderer.width(), kWidth_px);
  EXPECT_EQ(renderer.height(), kHeight_px);
  ASSERT_EQ(renderer.rgb().size(), static_cast<std::size_t>(kWidth_px * kHeight_px * 3));
  for (const std::uint8_t value : renderer.rgb()) {
    ASSERT_EQ(value, 0);
  }
}

TEST(OffscreenRenderer, DrawsTheBackgroundWhereNothingIs) {
  OffscreenRenderer renderer(kWidth_px, kHeight_px);
  renderer.render({}, {}, {}, topDownCamera(), testLighting());
  const Pixel expected = toPixel(kBackground);
  for (int row = 0; row < kHeight_px; ++row) {
    for (int column = 0; column < kWidth_px; ++column) {
      ASSERT_LE(maxChannelDifference(pixelAt(renderer, column, row), expected),
                kClearTolerance_levels)
          << "at " << column << ", " << row;
    }
  }
}

TEST(OffscreenRenderer, DrawsALitRedBoxAtTheImageCentreAndNowhereElse) {
  OffscreenRenderer renderer(kWidth_px, kHeight_px);
  const MeshId box = renderer.uploadMesh(boxMesh({1.0f, 1.0f, 0.2f}));
  renderer.render({placed(box, Eigen::Vector3f::Zero(), kRed)}, {}, {}, topDownCamera(),
                  testLighting());
  saveIfRequested(renderer, "red_box_top_down");

  // The top face (z = 0.1 m) spans +-0.5 m: +-16.8 px at 4.9 m depth.
  const Pixel red_top = toPixel(shade(kRed, Eigen::Vector3f::UnitZ(), testLighting()));
  EXPECT_TRUE(pixelNear(pixelAt(renderer, kWidth_px / 2, kHeight_px / 2), red_top,
                        kShadingTolerance_levels));
  const PixelIndex inside = topDownPixel(0.45, -0.45, 0.1);
  EXPECT_TRUE(
      pixelNear(pixelAt(renderer, inside.column, inside.row), red_top, kShadingTolerance_levels));
  const PixelIndex outside = topDownPixel(0.0, -0.6, 0.1);
  EXPECT_TRUE(pixelNear(pixelAt(renderer, outside.column, outside.row), toPixel(kBackground),
                        kClearTolerance_levels));
  EXPECT_TRUE(pixelNear(pixelAt(renderer, 0, 0), toPixel(kBackground), kClearTolerance_levels));
  EXPECT_TRUE(pixelNear(pixelAt(renderer, kWidth_px - 1, kHeight_px - 1), toPixel(kBackground),
                        kClearTolerance_levels));
}

TEST(OffscreenRenderer, PutsWorldPlusXAtTheImageTop) {
  // Rows are read back top-down: a box ahead (+x) of the camera's target
  // lands in the upper half of the image.
  OffscreenRenderer renderer(kWidth_px, kHeight_px);
  const MeshId box = renderer.uploadMesh(boxMesh({0.3f, 0.3f, 0.1f}));
  renderer.render({placed(box, {1.0f, 0.0f, 0.0f}, kRed)}, {}, {}, topDownCamera(), testLighting());
  const PixelIndex ahead = topDownPixel(1.0, 0.0, 0.05);
  EXPECT_LT(ahead.row, kHeight_px / 2);
  EXPECT_GT(pixelAt(renderer, ahead.column, ahead.row)[0], 200);
  const PixelIndex mirrored = topDownPixel(-1.0, 0.0, 0.05);
  EXPECT_TRUE(pixelNear(pixelAt(renderer, mirrored.column, mirrored.row), toPixel(kBackground),
                        kClearTolerance_levels));
}

TEST(OffscreenRenderer, LightsTheSunFacingSideBrighterThanTheShadedSide) {
  // A unit cube turned 45 deg about z, seen edge-on from +x: its
  // (+x+y)-facing side is on the image's right, its (+x-y)-facing side on
  // the left. The sun lies towards +y, so only the right side gets it.
  Lighting lighting = testLighting();
  lighting.sun_direction_W = Eigen::Vector3f::UnitY();
  Camera camera;
  camera.eye_W = {5.0f, 0.0f, 0.0f};
  camera.target_W = Eigen::Vector3f::Zero();
  camera.up_W = Eigen::Vector3f::UnitZ();
  camera.fov_y_deg = kFovY_deg;
  OffscreenRenderer renderer(kWidth_px, kHeight_px);
  const MeshId cube = renderer.uploadMesh(boxMesh({1.0f, 1.0f, 1.0f}));
  renderer.render({placed(cube, Eigen::Vector3f::Zero(), kWhite, static_cast<float>(kPi / 4))}, {},
                  {}, camera, lighting);
  saveIfRequested(renderer, "cube_lit_side");

  // 0.15 m either side of the front edge, at 4.4 m depth: about 5.6 px.
  const Pixel lit = pixelAt(renderer, kWidth_px / 2 + 5, kHeight_px / 2);
  const Pixel shaded = pixelAt(renderer, kWidth_px / 2 - 6, kHeight_px / 2);
  const float s = std::sqrt(0.5f);
  EXPECT_TRUE(
      pixelNear(lit, toPixel(shade(kWhite, {s, s, 0.0f}, lighting)), kShadingTolerance_levels));
  EXPECT_TRUE(
      pixelNear(shaded, toPixel(shade(kWhite, {s, -s, 0.0f}, lighting)), kShadingTolerance_levels));
  // Sun-facing 0.62, shaded 0.2 (linear): about 80 levels apart in sRGB.
  EXPECT_GT(brightness(lit), brightness(shaded) + 3 * 50);
}

TEST(OffscreenRenderer, HidesAFarObjectBehindANearOneWhateverTheDrawOrder) {
  OffscreenRenderer renderer(kWidth_px, kHeight_px);
  const MeshId box = renderer.uploadMesh(boxMesh({0.5f, 0.5f, 0.5f}));
  const DrawItem near = placed(box, {0.0f, 0.0f, 2.0f}, kGreen);
  const DrawItem far = placed(box, {0.0f, 0.0f, 0.0f}, kRed);
  const Pixel green_top = toPixel(shade(kGreen, Eigen::Vector3f::UnitZ(), testLighting()));
  for (const std::vector<DrawItem>& items : {std::vector<DrawItem>{near, far}, {far, near}}) {
    renderer.render(items, {}, {}, topDownCamera(), testLighting());
    EXPECT_TRUE(pixelNear(pixelAt(renderer, kWidth_px / 2, kHeight_px / 2), green_top,
                          kShadingTolerance_levels));
  }
}

TEST(OffscreenRenderer, DrawsALineWhereItProjects) {
  // Along world y at x = 0.5 m: a horizontal line 16.5 px above the centre
  // (row 43.5 in window coordinates), from column 14 to 145.
  OffscreenRenderer renderer(kWidth_px, kHeight_px);
  const LineSegment line{{0.5f, -2.0f, 0.0f}, {0.5f, 2.0f, 0.0f}, kYellow};
  renderer.render({}, {line}, {}, topDownCamera(), testLighting());
  saveIfRequested(renderer, "line_top_down");
  const int line_row = topDownPixel(0.5, 0.0).row;
  for (const int column : {30, 80, 130}) {
    EXPECT_TRUE(
        pixelNear(pixelAt(renderer, column, line_row), toPixel(kYellow), kClearTolerance_levels));
    EXPECT_TRUE(pixelNear(pixelAt(renderer, column, line_row - 4), toPixel(kBackground),
                          kClearTolerance_levels));
    EXPECT_TRUE(pixelNear(pixelAt(renderer, column, line_row + 4), toPixel(kBackground),
                          kClearTolerance_levels));
  }
  // Beyond the end at y = +2 m (column 14).
  EXPECT_TRUE(
      pixelNear(pixelAt(renderer, 8, line_row), toPixel(kBackground), kClearTolerance_levels));
}

// Pixels in a column, near `row`, that show more line than background.
int lineThicknessAt(const OffscreenRenderer& renderer, int column, int row, const Rgb& line) {
  int count = 0;
  for (int r = row - 10; r <= row + 10; ++r) {
    count += closerTo(pixelAt(renderer, column, r), toPixel(line), toPixel(kBackground)) ? 1 : 0;
  }
  return count;
}

TEST(OffscreenRenderer, DrawsLinesAsWideAsTheStyleSaysAt1280x720) {
  constexpr int kWidth = 1280;
  constexpr int kHeight = 720;
  // A line covers width rows, give or take a partly covered one.
  constexpr int kThicknessTolerance_px = 1;
  OffscreenRenderer renderer(kWidth, kHeight);
  const LineSegment beam{{0.5f, -2.0f, 0.0f}, {0.5f, 2.0f, 0.0f}, kYellow};
  const PixelIndex on_line = topDownPixel(0.5, 0.0, 0.0, kWidth, kHeight);
  for (const float width_px : {2.0f, 4.0f}) {
    renderer.setOverlayStyle({width_px, 7.0f});
    renderer.render({}, {beam}, {}, topDownCamera(), testLighting());
    EXPECT_NEAR(lineThicknessAt(renderer, on_line.column, on_line.row, kYellow), width_px,
                kThicknessTolerance_px);
  }
}

// Pixels in a square around (column, row) that show more marker than background.
int dotArea_px(const OffscreenRenderer& renderer, PixelIndex centre, const Rgb& marker,
               const Pixel& surroundings) {
  int area = 0;
  for (int r = centre.row - 8; r <= centre.row + 8; ++r) {
    for (int c = centre.column - 8; c <= centre.column + 8; ++c) {
      area += closerTo(pixelAt(renderer, c, r), toPixel(marker), surroundings) ? 1 : 0;
    }
  }
  return area;
}

// A 7 px dot covers pi * 3.5^2 = 38.5 px; its rim pixels may go either way.
constexpr double kDotArea_px = 38.5;
constexpr double kDotAreaTolerance_px = 9.0;

TEST(OffscreenRenderer, DrawsAMarkerAsARoundDotWhereItProjects) {
  OffscreenRenderer renderer(kWidth_px, kHeight_px);
  const Marker hit{{-0.5f, 0.5f, 0.0f}, kMagenta};
  renderer.render({}, {}, {hit}, topDownCamera(), testLighting());
  saveIfRequested(renderer, "marker_top_down");
  const PixelIndex centre = topDownPixel(-0.5, 0.5);
  EXPECT_TRUE(pixelNear(pixelAt(renderer, centre.column, centre.row), toPixel(kMagenta),
                        kClearTolerance_levels));
  EXPECT_TRUE(pixelNear(pixelAt(renderer, centre.column + 6, centre.row), toPixel(kBackground),
                        kClearTolerance_levels));
  EXPECT_TRUE(pixelNear(pixelAt(renderer, centre.column, centre.row - 6), toPixel(kBackground),
                        kClearTolerance_levels));
  EXPECT_NEAR(dotArea_px(renderer, centre, kMagenta, toPixel(kBackground)), kDotArea_px,
              kDotAreaTolerance_px);
}

TEST(OffscreenRenderer, ShowsAMarkerOnASurfaceWholeAndHidesOneBehindIt) {
  OffscreenRenderer renderer(kWidth_px, kHeight_px);
  const MeshId box = renderer.uploadMesh(boxMesh({1.0f, 1.0f, 0.2f}));
  const Pixel red_top = toPixel(shade(kRed, Eigen::Vector3f::UnitZ(), testLighting()));
  const Marker on_top{{0.0f, 0.0f, 0.1f}, kMagenta};  // exactly on the top face
  const Marker below{{0.0f, 0.0f, -1.5f}, kMagenta};  // well under the box
  const PixelIndex centre = topDownPixel(0.0, 0.0, 0.1);
  renderer.render({placed(box, Eigen::Vector3f::Zero(), kRed)}, {}, {on_top}, topDownCamera(),
                  testLighting());
  EXPECT_NEAR(dotArea_px(renderer, centre, kMagenta, red_top), kDotArea_px, kDotAreaTolerance_px);
  renderer.render({placed(box, Eigen::Vector3f::Zero(), kRed)}, {}, {below}, topDownCamera(),
                  testLighting());
  EXPECT_EQ(dotArea_px(renderer, centre, kMagenta, red_top), 0);
}

// Pixels that are neither background nor the box's colour: blends along edges.
int blendedPixels(const OffscreenRenderer& renderer, const Pixel& background, const Pixel& box) {
  int count = 0;
  for (int row = 0; row < renderer.height(); ++row) {
    for (int column = 0; column < renderer.width(); ++column) {
      const Pixel p = pixelAt(renderer, column, row);
      if (maxChannelDifference(p, background) > kShadingTolerance_levels &&
          maxChannelDifference(p, box) > kShadingTolerance_levels) {
        ++count;
      }
    }
  }
  return count;
}

TEST(OffscreenRenderer, AntiAliasesEdgesWithMultisampling) {
  // A box turned 30 deg has 4 slanted edges of about 35 px each; with 4
  // samples most edge pixels are blends, without multisampling none is.
  constexpr int kMinBlendedEdgePixels = 40;
  const Pixel box_colour = toPixel(shade(kWhite, Eigen::Vector3f::UnitZ(), testLighting()));
  for (const int samples : {1, 4}) {
    OffscreenRenderer renderer(kWidth_px, kHeight_px, samples);
    const MeshId box = renderer.uploadMesh(boxMesh({1.0f, 1.0f, 0.2f}));
    renderer.render({placed(box, Eigen::Vector3f::Zero(), kWhite, static_cast<float>(kPi / 6))}, {},
                    {}, topDownCamera(), testLighting());
    const int blended = blendedPixels(renderer, toPixel(kBackground), box_colour);
    if (samples == 1) {
      EXPECT_EQ(blended, 0);
    } else {
      EXPECT_GT(blended, kMinBlendedEdgePixels);
    }
  }
}

TEST(OffscreenRenderer, AntiAliasesEdgesWithFxaaAndLeavesFlatAreasAlone) {
  // The same turned box: FXAA blends along its edges (fewer pixels than 4x
  // multisampling, which also catches the shallowest steps), and the box's
  // inside and the background stay their colours.
  constexpr int kMinBlendedEdgePixels = 20;
  const Pixel box_colour = toPixel(shade(kWhite, Eigen::Vector3f::UnitZ(), testLighting()));
  OffscreenRenderer renderer(kWidth_px, kHeight_px, AntiAliasing::kFxaa);
  const MeshId box = renderer.uploadMesh(boxMesh({1.0f, 1.0f, 0.2f}));
  renderer.render({placed(box, Eigen::Vector3f::Zero(), kWhite, static_cast<float>(kPi / 6))}, {},
                  {}, topDownCamera(), testLighting());
  EXPECT_GT(blendedPixels(renderer, toPixel(kBackground), box_colour), kMinBlendedEdgePixels);
  EXPECT_TRUE(pixelNear(pixelAt(renderer, kWidth_px / 2, kHeight_px / 2), box_colour,
                        kShadingTolerance_levels));
  EXPECT_TRUE(pixelNear(pixelAt(renderer, 1, 1), toPixel(kBackground), kClearTolerance_levels));
}

TEST(OffscreenRenderer, TimesEachStageOfAFrame) {
  OffscreenRenderer renderer(kWidth_px, kHeight_px, AntiAliasing::kFxaa);
  const MeshId box = renderer.uploadMesh(boxMesh({1.0f, 1.0f, 0.2f}));
  renderer.render({placed(box, Eigen::Vector3f::Zero(), kWhite), placed(box, {1, 1, 0}, kRed)}, {},
                  {}, topDownCamera(), testLighting());
  const FrameTimes& times = renderer.lastFrameTimes();
  EXPECT_GT(times.draw_s, 0.0);
  EXPECT_GT(times.antialias_s, 0.0);
  EXPECT_GT(times.readback_s, 0.0);
  EXPECT_EQ(times.triangles, 2 * 12);  // a box is 6 faces of 2 triangles
}

TEST(OffscreenRenderer, ReplacedMeshIsDrawnInsteadOfTheOldOne) {
  OffscreenRenderer renderer(kWidth_px, kHeight_px);
  const MeshId mesh = renderer.uploadMesh(boxMesh({1.0f, 1.0f, 0.2f}));
  const std::vector<DrawItem> items{placed(mesh, Eigen::Vector3f::Zero(), kRed)};
  const PixelIndex near_the_edge = topDownPixel(0.0, 0.4, 0.1);
  renderer.render(items, {}, {}, topDownCamera(), testLighting());
  EXPECT_GT(pixelAt(renderer, near_the_edge.column, near_the_edge.row)[0], 200);

  renderer.replaceMesh(mesh, boxMesh({0.5f, 0.5f, 0.2f}));
  renderer.render(items, {}, {}, topDownCamera(), testLighting());
  EXPECT_TRUE(pixelNear(pixelAt(renderer, near_the_edge.column, near_the_edge.row),
                        toPixel(kBackground), kClearTolerance_levels));
  EXPECT_GT(pixelAt(renderer, kWidth_px / 2, kHeight_px / 2)[0], 200);
}

TEST(OffscreenRenderer, RendersTheSameSceneToTheSameBytes) {
  OffscreenRenderer renderer(kWidth_px, kHeight_px);
  const MeshId sphere = renderer.uploadMesh(sphereMesh(0.4f));
  const std::vector<DrawItem> items{placed(sphere, {0.2f, 0.1f, 0.0f}, kGreen)};
  const std::vector<LineSegment> lines{{{0, 0, 1}, {1, 1, 0}, kYellow}};
  const std::vector<Marker> markers{{{1, 1, 0}, kMagenta}};
  renderer.render(items, lines, markers, topDownCamera(), testLighting());
  const std::vector<std::uint8_t> first = renderer.rgb();
  renderer.render(items, lines, markers, topDownCamera(), testLighting());
  EXPECT_EQ(renderer.rgb(), first);
}

TEST(OffscreenRenderer, KeepsTwoRenderersOnOneThreadApart) {
  OffscreenRenderer red_view(kWidth_px, kHeight_px);
  OffscreenRenderer green_view(64, 48);
  const MeshId red_box = red_view.uploadMesh(boxMesh({1.0f, 1.0f, 0.2f}));
  const MeshId green_box = green_view.uploadMesh(boxMesh({2.0f, 2.0f, 0.2f}));
  for (int frame = 0; frame < 2; ++frame) {
    red_view.render({placed(red_box, Eigen::Vector3f::Zero(), kRed)}, {}, {}, topDownCamera(),
                    testLighting());
    green_view.render({placed(green_box, Eigen::Vector3f::Zero(), kGreen)}, {}, {}, topDownCamera(),
                      testLighting());
  }
  EXPECT_GT(pixelAt(red_view, kWidth_px / 2, kHeight_px / 2)[0], 200);
  EXPECT_GT(pixelAt(green_view, 32, 24)[1], 200);
}

TEST(OffscreenRenderer, RejectsMalformedMeshesAndUnknownIds) {
  OffscreenRenderer renderer(kWidth_px, kHeight_px);
  MeshData bad = boxMesh({1.0f, 1.0f, 1.0f});
  bad.indices[4] = 1000;
  EXPECT_THROW(renderer.uploadMesh(bad), std::invalid_argument);
  EXPECT_THROW(renderer.uploadMesh(MeshData{}), std::invalid_argument);
  const MeshId box = renderer.uploadMesh(boxMesh({1.0f, 1.0f, 1.0f}));
  EXPECT_THROW(renderer.replaceMesh(box, bad), std::invalid_argument);
  EXPECT_THROW(renderer.replaceMesh(box + 1, boxMesh({1.0f, 1.0f, 1.0f})), std::invalid_argument);
  EXPECT_THROW(renderer.render({placed(box + 1, Eigen::Vector3f::Zero(), kRed)}, {}, {},
                               topDownCamera(), testLighting()),
               std::invalid_argument);
}

TEST(OffscreenRenderer, RejectsBadCamerasLightsPointsAndStyles) {
  OffscreenRenderer renderer(kWidth_px, kHeight_px);
  Camera bad_camera = topDownCamera();
  bad_camera.up_W = Eigen::Vector3f::UnitZ();  // along the line of sight
  EXPECT_THROW(renderer.render({}, {}, {}, bad_camera, testLighting()), std::invalid_argument);
  Lighting no_sun = testLighting();
  no_sun.sun_direction_W = Eigen::Vector3f::Zero();
  EXPECT_THROW(renderer.render({}, {}, {}, topDownCamera(), no_sun), std::invalid_argument);
  const Marker nowhere{{std::nanf(""), 0.0f, 0.0f}, kMagenta};
  EXPECT_THROW(renderer.render({}, {}, {nowhere}, topDownCamera(), testLighting()),
               std::invalid_argument);
  EXPECT_THROW(renderer.setOverlayStyle({0.5f, 7.0f}), std::invalid_argument);
  EXPECT_THROW(renderer.setOverlayStyle({2.0f, 10000.0f}), std::invalid_argument);
}

// Heights of a V-groove along x (60 mm wide, 70 mm deep, centred on y = 0)
// in flat soil, plus an optional roughness of up to +-2.5 mm from a fixed
// integer hash (deterministic, no random generator).
std::vector<float> grooveField(int nx, int ny, double spacing_m, double origin_y_m, bool rough) {
  std::vector<float> heights_m;
  for (int iy = 0; iy < ny; ++iy) {
    const double y_m = origin_y_m + iy * spacing_m;
    const double groove_m = std::max(0.0, 0.07 * (1.0 - std::abs(y_m) / 0.03));
    for (int ix = 0; ix < nx; ++ix) {
      std::uint32_t hash =
          static_cast<std::uint32_t>(ix) * 73856093u ^ static_cast<std::uint32_t>(iy) * 19349663u;
      hash = (hash ^ (hash >> 13)) * 0x5bd1e995u;
      const double bump_m = rough ? 0.0025 * ((hash >> 8) % 2001 / 1000.0 - 1.0) : 0.0;
      heights_m.push_back(static_cast<float>(bump_m - groove_m));
    }
  }
  return heights_m;
}

TEST(OffscreenRenderer, ShowsTheWallsOfAGrooveLitDifferently) {
  // 5 mm samples over 1 m x 0.4 m, seen from 0.6 m above the groove, with
  // the sun low towards +y: the wall that faces +y (at y < 0, image right)
  // is lit, the other one is not; the flat soil either side is alike.
  constexpr double kSpacing_m = 0.005;
  const int nx = 201;
  const int ny = 81;
  const std::vector<float> heights = grooveField(nx, ny, kSpacing_m, -0.2, false);
  const HeightGridView<float> grid{heights.data(), nx,         ny,        nx,
                                   {-0.5, -0.2},   kSpacing_m, kSpacing_m};
  Lighting lighting = testLighting();
  lighting.sun_direction_W = Eigen::Vector3f(0.0f, 0.6f, 0.8f);
  const float camera_height_m = 0.6f;

  OffscreenRenderer renderer(kWidth_px, kHeight_px);
  const MeshId terrain = renderer.uploadMesh(gridMesh(grid));
  renderer.render({placed(terrain, Eigen::Vector3f::Zero(), kSoil)}, {}, {},
                  topDownCamera(camera_height_m), lighting);
  saveIfRequested(renderer, "groove_top_down");

  const auto seen = [&](double y_m, double z_m) {
    const PixelIndex index = topDownPixel(0.0, y_m, z_m, kWidth_px, kHeight_px, camera_height_m);
    return pixelAt(renderer, index.column, index.row);
  };
  const float wall_slope = 0.07f / 0.03f;
  const Eigen::Vector3f lit_wall = Eigen::Vector3f(0.0f, wall_slope, 1.0f).normalized();
  const Eigen::Vector3f shaded_wall = Eigen::Vector3f(0.0f, -wall_slope, 1.0f).normalized();
  EXPECT_TRUE(pixelNear(seen(-0.015, -0.035), toPixel(shade(kSoil, lit_wall, lighting)),
                        kShadingTolerance_levels));
  EXPECT_TRUE(pixelNear(seen(0.015, -0.035), toPixel(shade(kSoil, shaded_wall, lighting)),
                        kShadingTolerance_levels));
  EXPECT_GT(brightness(seen(-0.015, -0.035)), brightness(seen(0.015, -0.035)) + 100);
  EXPECT_TRUE(pixelNear(seen(-0.15, 0.0), seen(0.15, 0.0), kShadingTolerance_levels));
}

// Standard deviation of brightness over a square of the image centre [8-bit levels].
double centreContrast(const OffscreenRenderer& renderer, int half_size_px) {
  double sum = 0.0;
  double sum_of_squares = 0.0;
  int count = 0;
  for (int row = renderer.height() / 2 - half_size_px; row < renderer.height() / 2 + half_size_px;
       ++row) {
    for (int column = renderer.width() / 2 - half_size_px;
         column < renderer.width() / 2 + half_size_px; ++column) {
      const double b = brightness(pixelAt(renderer, column, row)) / 3.0;
      sum += b;
      sum_of_squares += b * b;
      ++count;
    }
  }
  const double mean = sum / count;
  return std::sqrt(std::max(0.0, sum_of_squares / count - mean * mean));
}

TEST(OffscreenRenderer, ShowsSoilRoughnessOnADecimatedTerrain) {
  // +-2.5 mm white-noise roughness on a 5 mm grid, drawn every 2nd sample
  // (10 mm), seen from 1 m, away from the groove, under a low sun that
  // brings relief out as it does in the field. Smooth soil is one flat
  // colour; the rough one varies by about 2.5 levels (standard deviation) on
  // this dark soil, and at least the threshold below.
  constexpr double kMinRoughContrast_levels = 1.5;
  constexpr double kMaxSmoothContrast_levels = 0.5;
  constexpr double kSpacing_m = 0.005;
  const int nx = 161;
  const int ny = 161;
  Lighting lighting = testLighting();
  lighting.sun_direction_W = Eigen::Vector3f(0.8f, 0.3f, 0.5f);  // 30 deg above the horizon
  double contrast[2] = {0.0, 0.0};
  for (const bool rough : {false, true}) {
    // Soil 0.2..1.0 m to the left of the groove: flat but for the roughness.
    const std::vector<float> heights = grooveField(nx, ny, kSpacing_m, 0.2, rough);
    const HeightGridView<float> grid{heights.data(), nx,         ny,        nx,
                                     {-0.4, -0.4},   kSpacing_m, kSpacing_m};
    OffscreenRenderer renderer(kWidth_px, kHeight_px);
    const MeshId terrain = renderer.uploadMesh(gridMesh(grid, 2));
    renderer.render({placed(terrain, Eigen::Vector3f::Zero(), kSoil)}, {}, {}, topDownCamera(1.0f),
                    lighting);
    saveIfRequested(renderer, rough ? "soil_rough" : "soil_smooth");
    contrast[rough ? 1 : 0] = centreContrast(renderer, 40);
  }
  EXPECT_LT(contrast[0], kMaxSmoothContrast_levels);
  EXPECT_GT(contrast[1], kMinRoughContrast_levels);
}

// The depth of the test field's groove at y [m] (0 outside it).
double grooveDepth_m(double y_m) { return std::max(0.0, 0.07 * (1.0 - std::abs(y_m) / 0.03)); }

TEST(OffscreenRenderer, RendersAFieldSceneAt1280x720WithSkyOverlaysAndSoil) {
  // A look along the row: a terrain window with a rough groove, a row of
  // plants beside it, an implement box with a fan of laser beams in front
  // and their hit markers on the soil.
  // 4 m x 2.5 m at 10 mm.
  constexpr double kSpacing_m = 0.01;
  const int nx = 401;
  const int ny = 251;
  const std::vector<float> heights = grooveField(nx, ny, kSpacing_m, -1.25, true);
  const HeightGridView<float> grid{heights.data(), nx,         ny,        nx,
                                   {-1.0, -1.25},  kSpacing_m, kSpacing_m};
  constexpr int kWidth = 1280;
  constexpr int kHeight = 720;
  OffscreenRenderer renderer(kWidth, kHeight);
  const MeshId terrain = renderer.uploadMesh(gridMesh(grid));
  const MeshId leaf_ball = renderer.uploadMesh(sphereMesh(0.06f, 16, 8));
  const MeshId stem = renderer.uploadMesh(cylinderMesh(0.005f, 0.15f, 8));
  const MeshId implement = renderer.uploadMesh(boxMesh({0.25f, 0.6f, 0.15f}));
  std::vector<DrawItem> items{placed(terrain, Eigen::Vector3f::Zero(), kSoil),
                              placed(implement, {0.3f, 0.0f, 0.55f}, {0.6f, 0.08f, 0.02f})};
  for (int plant = 0; plant < 20; ++plant) {
    const float x_m = 0.8f + 0.1f * static_cast<float>(plant);
    items.push_back(placed(stem, {x_m, 0.375f, 0.075f}, kLeaf));
    items.push_back(placed(leaf_ball, {x_m, 0.375f, 0.17f}, kLeaf));
  }
  const Rgb beam_colour{1.0f, 0.1f, 0.05f};
  const Rgb hit_colour{1.0f, 1.0f, 0.1f};
  const Eigen::Vector3f sensor_W(0.45f, 0.0f, 0.5f);
  std::vector<LineSegment> beams;
  std::vector<Marker> hits;
  for (int beam = 0; beam < 9; ++beam) {
    const double y_m = -0.2 + 0.05 * beam;
    const Eigen::Vector3f hit_W(1.0f, static_cast<float>(y_m),
                                static_cast<float>(-grooveDepth_m(y_m)));
    beams.push_back({sensor_W, hit_W, beam_colour});
    hits.push_back({hit_W, hit_colour});
  }
  Camera camera;
  camera.eye_W = {-1.2f, -1.4f, 1.3f};
  camera.target_W = {1.0f, 0.1f, 0.0f};
  camera.up_W = Eigen::Vector3f::UnitZ();
  camera.fov_y_deg = 45.0f;
  renderer.render(items, beams, hits, camera, Lighting{});
  saveIfRequested(renderer, "field_scene");

  const Pixel sky = toPixel(Lighting{}.background);
  EXPECT_TRUE(pixelNear(pixelAt(renderer, kWidth / 2, 0), sky, kClearTolerance_levels));
  EXPECT_GT(maxChannelDifference(pixelAt(renderer, kWidth / 2, kHeight - 1), sky), 40);
  std::set<std::array<int, 3>> colours;
  for (std::size_t i = 0; i < renderer.rgb().size(); i += 3) {
    colours.insert({renderer.rgb()[i], renderer.rgb()[i + 1], renderer.rgb()[i + 2]});
  }
  // Shaded relief, plants and overlays give thousands of colours; a broken
  // shader gives a handful.
  EXPECT_GT(colours.size(), 1000u);
  // The unlit beams and hit dots show in their own colours.
  const auto shown = [&](const Rgb& colour) {
    const Pixel wanted = toPixel(colour);
    int count = 0;
    for (int row = 0; row < kHeight; ++row) {
      for (int column = 0; column < kWidth; ++column) {
        const bool match =
            maxChannelDifference(pixelAt(renderer, column, row), wanted) <= kClearTolerance_levels;
        count += match ? 1 : 0;
      }
    }
    return count;
  };
  EXPECT_GT(shown(beam_colour), 100);
  EXPECT_GT(shown(hit_colour), 9 * 10);
}

}  // namespace
}  // namespace rowsim::render
