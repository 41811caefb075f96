// Encodes rendered frames into an H.264 .mp4 by piping raw RGB24 into
// Debian's ffmpeg executable (libx264, yuv420p, preset veryfast, moov atom
// at the front so the file plays while it downloads).
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <vector>

namespace rowsim {
class ChildProcess;
}

namespace rowsim::render {

class VideoEncoder {
 public:
  // Starts ffmpeg writing `output_mp4` (overwritten if present) at `fps`
  // frames/s. Throws std::invalid_argument for settings that
  // validateVideoSettings rejects or a path not ending in .mp4, and
  // std::runtime_error if ffmpeg is missing, the output's folder does not
  // exist, or ffmpeg cannot start.
  VideoEncoder(const std::filesystem::path& output_mp4, int width_px, int height_px, int fps);
  // If finish() was not called, ends the file with the frames given so far
  // and waits for ffmpeg; never throws.
  ~VideoEncoder();
  VideoEncoder(VideoEncoder&&) noexcept;
  VideoEncoder& operator=(VideoEncoder&&) noexcept;

  // Appends one frame: width * height * 3 bytes, sRGB, rows top-down (as
  // OffscreenRenderer::rgb()). Blocks while ffmpeg is behind. Throws
  // std::invalid_argument for a wrong size, std::runtime_error (with
  // ffmpeg's stderr) if ffmpeg has failed or after finish().
  void addFrame(const std::vector<std::uint8_t>& rgb);

  // Ends the input and waits for ffmpeg to write the file. Throws
  // std::runtime_error, with the tail of ffmpeg's stderr, if ffmpeg fails
  // or no frame was added. A second call does nothing.
  void finish();

  int frameCount() const;

 private:
  std::filesystem::path output_mp4_;
  int width_px_ = 0;
  int height_px_ = 0;
  int frame_count_ = 0;
  std::unique_ptr<ChildProcess> ffmpeg_;  // null once finished or failed
};

}  // namespace rowsim::render
