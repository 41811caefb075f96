#include "render/drawing/video/video_encoder.hpp"

#include <algorithm>
#include <cctype>
#include <stdexcept>
#include <string>

#include "render/drawing/video/video_settings.hpp"
#include "sim/process/child_process.hpp"

namespace rowsim::render {
namespace {

// veryfast: about 3x the speed of x264's default "medium" for a slightly
// larger file. CRF 20: visually clean for rendered scenes with thin lines.
constexpr const char* kX264Preset = "veryfast";
constexpr const char* kX264Crf = "20";

bool hasMp4Extension(const std::filesystem::path& path) {
  std::string extension = path.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension == ".mp4";
}

std::vector<std::string> ffmpegArguments(const std::filesystem::path& output_mp4, int width_px,
                                         int height_px, int fps) {
  return {"ffmpeg", "-hide_banner", "-loglevel", "error", "-nostats",
          // Input: raw frames on stdin.
          "-f", "rawvideo", "-pix_fmt", "rgb24", "-video_size",
          std::to_string(width_px) + "x" + std::to_string(height_px), "-framerate",
          std::to_string(fps), "-i", "pipe:0",
          // Output: H.264 that every player reads.
          "-an", "-c:v", "libx264", "-preset", kX264Preset, "-crf", kX264Crf, "-pix_fmt", "yuv420p",
          "-movflags", "+faststart", "-f", "mp4", "-y",
          // Absolute, so a name starting with '-' is not read as an option.
          std::filesystem::absolute(output_mp4).string()};
}

}  // namespace

VideoEncoder::VideoEncoder(const std::filesystem::path& output_mp4, int width_px, int height_px,
                           int fps)
    : output_mp4_(output_mp4), width_px_(width_px), height_px_(height_px) {
  validateVideoSettings(width_px, height_px, fps);
  if (!hasMp4Extension(output_mp4)) {
    throw std::invalid_argument("VideoEncoder output '" + output_mp4.string() +
                                "' must end in .mp4");
  }
  const std::filesystem::path folder = std::filesystem::absolute(output_mp4).parent_path();
  if (!std::filesystem::is_directory(folder)) {
    throw std::runtime_error("VideoEncoder output folder '" + folder.string() + "' does not exist");
  }
  ffmpeg_ = std::make_unique<ChildProcess>(
      ffmpegArguments(output_mp4, width_px, height_px, fps),
      ChildOutputs{ChildOutputs::Stdout::kDiscard, ChildOutputs::Stderr::kKeepTail, ""});
}

VideoEncoder::~VideoEncoder() {
  if (!ffmpeg_) return;
  // Let ffmpeg end the file with the frames it has; on SIGINT/SIGTERM the
  // ChildProcess destructor stops it instead.
  try {
    ffmpeg_->waitForExit();
  } catch (...) {
  }
}
VideoEncoder::VideoEncoder(VideoEncoder&&) noexcept = default;
VideoEncoder& VideoEncoder::operator=(VideoEncoder&&) noexcept = default;

void VideoEncoder::addFrame(const std::vector<std::uint8_t>& rgb) {
  if (!ffmpeg_) {
    throw std::runtime_error("VideoEncoder '" + output_mp4_.string() +
                             "': addFrame after finish() or a failure");
  }
  const std::size_t expected_bytes =
      static_cast<std::size_t>(width_px_) * static_cast<std::size_t>(height_px_) * 3;
  if (rgb.size() != expected_bytes) {
    throw std::invalid_argument("VideoEncoder '" + output_mp4_.string() + "': frame has " +
                                std::to_string(rgb.size()) + " bytes; expected " +
                                std::to_string(expected_bytes) + " (" + std::to_string(width_px_) +
                                "x" + std::to_string(height_px_) + " RGB)");
  }
  // Blocks while ffmpeg is behind; kClosed: it stopped reading (it exited).
  if (ffmpeg_->writeAll(rgb.data(), rgb.size(), Deadline::max()) != StreamStatus::kOk) {
    const ExitStatus status = ffmpeg_->waitForExit();
    const std::string messages = ffmpeg_->stderrTail();
    ffmpeg_.reset();
    throw std::runtime_error("ffmpeg stopped reading frames for '" + output_mp4_.string() +
                             "' at frame " + std::to_string(frame_count_) + "; it " +
                             status.describe() + ": " + messages);
  }
  ++frame_count_;
}

void VideoEncoder::finish() {
  if (!ffmpeg_) {
    return;
  }
  const ExitStatus status = ffmpeg_->waitForExit();
  const std::string messages = ffmpeg_->stderrTail();
  ffmpeg_.reset();
  if (frame_count_ == 0) {
    throw std::runtime_error("VideoEncoder '" + output_mp4_.string() +
                             "': finish() without any frame; a video needs at least one");
  }
  if (status.signalled || status.code != 0) {
    throw std::runtime_error("ffmpeg failed to write '" + output_mp4_.string() + "'; it " +
                             status.describe() + ": " + messages);
  }
}

int VideoEncoder::frameCount() const { return frame_count_; }

}  // namespace rowsim::render
