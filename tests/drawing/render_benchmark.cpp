// Costs of the rendering chain at 1280 x 720: a frame (draw and readback)
// at about 50 k and 120 k triangles, PNG writing at zlib levels 1 and 6, and
// H.264 encoding per frame. Run by hand: render_benchmark
// [--benchmark_filter=...]. Not a test.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <vector>

#include "render/drawing/gl/grid_mesh.hpp"
#include "render/drawing/gl/offscreen_renderer.hpp"
#include "render/drawing/gl/primitive_meshes.hpp"
#include "render/drawing/image/png_writer.hpp"
#include "render/drawing/video/video_encoder.hpp"

namespace rowsim::render {
namespace {

constexpr int kWidth_px = 1280;
constexpr int kHeight_px = 720;
constexpr int kPlants = 40;
constexpr int kPlantSegments = 24;
constexpr int kPlantRings = 12;

// A field-like scene: a terrain window with a groove, a row of plants, a
// laser fan with hit markers, looked at along the row. The terrain's grid
// is sized so the whole scene has about `triangles` triangles.
struct BenchmarkScene {
  BenchmarkScene(OffscreenRenderer& renderer, int triangles) {
    const MeshData plant = sphereMesh(0.06f, kPlantSegments, kPlantRings);
    const int plant_triangles = kPlants * static_cast<int>(plant.indices.size() / 3);
    // A 4 m x 1.5 m window with cells of equal size: 2 (nx-1)(ny-1) triangles.
    const double cell_m = std::sqrt(2.0 * 4.0 * 1.5 / (triangles - plant_triangles));
    const int nx = static_cast<int>(4.0 / cell_m) + 1;
    const int ny = static_cast<int>(1.5 / cell_m) + 1;
    std::vector<float> heights_m;
    for (int iy = 0; iy < ny; ++iy) {
      const double y_m = -0.75 + iy * cell_m;
      for (int ix = 0; ix < nx; ++ix) {
        const double groove_m = std::max(0.0, 0.07 * (1.0 - std::abs(y_m) / 0.03));
        heights_m.push_back(
            static_cast<float>(0.002 * std::sin(ix * 1.3) * std::cos(iy * 0.7) - groove_m));
      }
    }
    const HeightGridView<float> grid{heights_m.data(), nx, ny, nx, {0.0, -0.75}, cell_m, cell_m};
    const MeshData terrain_mesh = gridMesh(grid);
    triangle_count = static_cast<int>(terrain_mesh.indices.size() / 3) + plant_triangles;
    const MeshId terrain = renderer.uploadMesh(terrain_mesh);
    const MeshId plant_id = renderer.uploadMesh(plant);
    DrawItem soil;
    soil.mesh = terrain;
    soil.colour = {0.35f, 0.25f, 0.18f};
    items.push_back(soil);
    for (int i = 0; i < kPlants; ++i) {
      DrawItem leaf;
      leaf.mesh = plant_id;
      leaf.X_WM = Eigen::Translation3f(0.2f + 0.09f * static_cast<float>(i), 0.375f, 0.1f);
      leaf.colour = {0.12f, 0.45f, 0.08f};
      items.push_back(leaf);
    }
    const Eigen::Vector3f sensor_W(0.75f, 0.0f, 0.45f);
    for (int beam = 0; beam < 32; ++beam) {
      const Eigen::Vector3f hit_W(1.2f, -0.2f + 0.0125f * static_cast<float>(beam), -0.03f);
      lines.push_back({sensor_W, hit_W, {1.0f, 0.1f, 0.05f}});
      markers.push_back({hit_W, {1.0f, 1.0f, 0.1f}});
    }
    camera.eye_W = {-0.6f, -0.9f, 1.1f};
    camera.target_W = {1.5f, 0.1f, 0.0f};
    camera.up_W = Eigen::Vector3f::UnitZ();
  }

  std::vector<DrawItem> items;
  std::vector<LineSegment> lines;
  std::vector<Marker> markers;
  Camera camera;
  Lighting lighting;
  int triangle_count = 0;
};

void BM_RenderFrame(benchmark::State& state) {
  OffscreenRenderer renderer(kWidth_px, kHeight_px, static_cast<int>(state.range(1)));
  BenchmarkScene scene(renderer, static_cast<int>(state.range(0)));
  for (auto _ : state) {
    renderer.render(scene.items, scene.lines, scene.markers, scene.camera, scene.lighting);
    benchmark::DoNotOptimize(renderer.rgb().data());
  }
  state.counters["triangles"] = scene.triangle_count;
  state.counters["fps"] = benchmark::Counter(1.0, benchmark::Counter::kIsIterationInvariantRate);
}
// Arguments: target triangles, MSAA samples (4 is the default; 1 for comparison).
BENCHMARK(BM_RenderFrame)
    ->Args({50000, 4})
    ->Args({120000, 4})
    ->Args({50000, 1})
    ->Args({120000, 1})
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()  // llvmpipe draws on worker threads: count them all
    ->UseRealTime();

// A rendered frame, as the PNG and video benchmarks' input.
std::vector<std::uint8_t> renderedFrame(float eye_x_m = -0.6f) {
  OffscreenRenderer renderer(kWidth_px, kHeight_px);
  BenchmarkScene scene(renderer, 50000);
  scene.camera.eye_W.x() = eye_x_m;
  renderer.render(scene.items, scene.lines, scene.markers, scene.camera, scene.lighting);
  return renderer.rgb();
}

void BM_WritePng(benchmark::State& state) {
  const std::vector<std::uint8_t> frame = renderedFrame();
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / "render_benchmark.png";
  for (auto _ : state) {
    writePng(path, kWidth_px, kHeight_px, frame, static_cast<int>(state.range(0)));
  }
  state.counters["kB"] = static_cast<double>(std::filesystem::file_size(path)) / 1000.0;
  std::filesystem::remove(path);
}
BENCHMARK(BM_WritePng)->Arg(1)->Arg(6)->Unit(benchmark::kMillisecond)->UseRealTime();

// One iteration: a whole 60-frame video (start ffmpeg, pipe the frames,
// wait for the file); s_per_frame divides by the frames.
void BM_EncodeVideo(benchmark::State& state) {
  constexpr int kFrames = 60;
  constexpr int kDistinctFrames = 6;
  std::vector<std::vector<std::uint8_t>> frames;
  for (int i = 0; i < kDistinctFrames; ++i) {
    frames.push_back(renderedFrame(-0.6f + 0.02f * static_cast<float>(i)));
  }
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / "render_benchmark.mp4";
  for (auto _ : state) {
    VideoEncoder encoder(path, kWidth_px, kHeight_px, 30);
    for (int frame = 0; frame < kFrames; ++frame) {
      encoder.addFrame(frames[static_cast<std::size_t>(frame % kDistinctFrames)]);
    }
    encoder.finish();
  }
  state.counters["s_per_frame"] = benchmark::Counter(
      kFrames, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  std::filesystem::remove(path);
}
BENCHMARK(BM_EncodeVideo)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace rowsim::render

BENCHMARK_MAIN();
