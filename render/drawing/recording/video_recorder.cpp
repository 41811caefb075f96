// The render observer: a frame every 1/fps of simulated time into the
// video, and a PNG still every still_interval_s (or every frame).

#include <malloc.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "render/drawing/image/png_writer.hpp"
#include "render/drawing/recording/run_recording.hpp"
#include "render/drawing/scene/camera_presets.hpp"
#include "render/drawing/scene/scene_renderer.hpp"
#include "render/drawing/video/video_encoder.hpp"
#include "render/drawing/video/video_settings.hpp"
#include "sim/core/input_error.hpp"

namespace rowsim::render {
namespace {

// Mesa's software rasteriser allocates and frees large buffers on every
// draw; glibc maps each afresh and the page faults cost more than drawing
// (measured: 30 ms against 3.6 ms a small frame). Serving them from a heap
// that is never trimmed back removes that. Process-wide, so it is set here,
// in the command-line tool's renderer, not in the render library.
const scenario::RenderParams& keepLargeBlocks(const scenario::RenderParams& params) {
  constexpr int kLarge_bytes = 256 << 20;
  mallopt(M_MMAP_THRESHOLD, kLarge_bytes);
  mallopt(M_TRIM_THRESHOLD, kLarge_bytes);
  return params;
}

class VideoRecorder : public run::RunObserver {
 public:
  VideoRecorder(const run::Simulation& sim, const std::filesystem::path& dir)
      : params_(keepLargeBlocks(sim.scenario().render)),
        scene_(sim, params_),
        video_(dir / "video.mp4", params_.width_px, params_.height_px, params_.fps),
        frames_dir_(dir / "frames") {
    std::filesystem::create_directories(frames_dir_);
    capture(sim);
  }

  void afterStep(const run::Simulation& sim) override {
    if (sim.time_s() + 1e-9 >= static_cast<double>(frame_) / params_.fps) capture(sim);
  }

  std::string progressNote() const override { return "frame " + std::to_string(frame_); }

  void finish(const run::Simulation& sim) override {
    scene_.draw(sim);
    writeStill(frame_);
    video_.finish();
  }

 private:
  void capture(const run::Simulation& sim) {
    scene_.draw(sim);
    video_.addFrame(scene_.rgb());
    const double t = static_cast<double>(frame_) / params_.fps;
    if (params_.every_frame_png || t + 1e-9 >= next_still_s_) {
      writeStill(frame_);
      next_still_s_ += params_.still_interval_s;
    }
    ++frame_;
  }

  void writeStill(long frame) {
    char name[32];
    std::snprintf(name, sizeof name, "%05ld.png", frame);
    writePng(frames_dir_ / name, scene_.width(), scene_.height(), scene_.rgb(), kStillCompression);
  }

  scenario::RenderParams params_;
  SceneRenderer scene_;
  VideoEncoder video_;
  std::filesystem::path frames_dir_;
  long frame_ = 0;
  double next_still_s_ = 0;
};

}  // namespace

void checkRenderSettings(const scenario::Scenario& s) {
  const std::string where = s.source.empty() ? std::string("render settings") : s.source.string();
  if (!isCameraPreset(s.render.camera)) {
    throw InputError(
        where, "render.camera: '" + s.render.camera + "'; expected chase, top, sensor or side");
  }
  try {
    validateVideoSettings(s.render.width_px, s.render.height_px, s.render.fps);
  } catch (const std::exception& e) {
    throw InputError(where, std::string("render: ") + e.what());
  }
}

std::vector<std::unique_ptr<run::RunObserver>> makeRenderObservers(
    const run::Simulation& sim, const std::filesystem::path& dir) {
  std::vector<std::unique_ptr<run::RunObserver>> observers;
  observers.push_back(std::make_unique<VideoRecorder>(sim, dir));
  return observers;
}

}  // namespace rowsim::render
