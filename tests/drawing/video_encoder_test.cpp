#include "render/drawing/video/video_encoder.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/process/executable_search.hpp"
#include "tests/support/scoped_environment.hpp"

namespace rowsim::render {
namespace {

constexpr int kWidth_px = 64;
constexpr int kHeight_px = 48;
constexpr int kFps = 10;

// The standard output of a shell command (the test's own ffprobe/ffmpeg calls).
std::string commandOutput(const std::string& command) {
  std::string output;
  if (std::FILE* pipe = ::popen(command.c_str(), "r")) {
    char buffer[4096];
    std::size_t count = 0;
    while ((count = std::fread(buffer, 1, sizeof(buffer), pipe)) > 0) {
      output.append(buffer, count);
    }
    ::pclose(pipe);
  }
  return output;
}

std::string quoted(const std::filesystem::path& path) { return "'" + path.string() + "'"; }

// "width,height,frames" of the first video stream, as ffprobe counts them.
std::string probeVideo(const std::filesystem::path& video) {
  std::string line = commandOutput(
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
      "stream=nb_read_frames,width,height -of csv=p=0 " +
      quoted(video));
  while (!line.empty() && (line.back() == '\n' || line.back() == '\r')) {
    line.pop_back();
  }
  return line;
}

std::vector<std::uint8_t> solidFrame(std::uint8_t r, std::uint8_t g, std::uint8_t b,
                                     int width_px = kWidth_px, int height_px = kHeight_px) {
  std::vector<std::uint8_t> rgb;
  for (int i = 0; i < width_px * height_px; ++i) {
    rgb.insert(rgb.end(), {r, g, b});
  }
  return rgb;
}

class VideoEncoderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!findExecutable("ffmpeg")) {
      GTEST_SKIP() << "ffmpeg is not installed";
    }
    // One folder per test: CTest may run the tests of this fixture at once.
    folder_ = std::filesystem::path(::testing::TempDir()) /
              ("video_encoder_" +
               std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    std::filesystem::create_directories(folder_);
  }
  void TearDown() override {
    if (!folder_.empty()) {
      std::filesystem::remove_all(folder_);
    }
  }

  std::filesystem::path folder_;
};

TEST_F(VideoEncoderTest, WritesEveryFrameAtTheGivenSize) {
  if (!findExecutable("ffprobe")) {
    GTEST_SKIP() << "ffprobe is not installed";
  }
  constexpr int kFrames = 12;
  const std::filesystem::path video = folder_ / "frames.mp4";
  VideoEncoder encoder(video, kWidth_px, kHeight_px, kFps);
  for (int frame = 0; frame < kFrames; ++frame) {
    encoder.addFrame(solidFrame(static_cast<std::uint8_t>(20 * frame), 100, 50));
  }
  encoder.finish();
  EXPECT_EQ(encoder.frameCount(), kFrames);
  EXPECT_EQ(probeVideo(video), "64,48,12");
  EXPECT_EQ(commandOutput("ffprobe -v error -select_streams v:0 -show_entries "
                          "stream=r_frame_rate,pix_fmt,codec_name -of csv=p=0 " +
                          quoted(video)),
            "h264,yuv420p,10/1\n");
}

TEST_F(VideoEncoderTest, KeepsTheChannelOrderOfTheFrames) {
  // A solid colour survives the trip through yuv420p to within a few levels
  // (limited-range YUV and chroma rounding); swapped red and blue would be
  // 150 levels off.
  constexpr int kColourTolerance_levels = 4;
  const std::filesystem::path video = folder_ / "colour.mp4";
  VideoEncoder encoder(video, kWidth_px, kHeight_px, kFps);
  encoder.addFrame(solidFrame(200, 100, 50));
  encoder.finish();
  const std::string decoded = commandOutput("ffmpeg -v error -i " + quoted(video) +
                                            " -frames:v 1 -f rawvideo -pix_fmt rgb24 pipe:1");
  ASSERT_EQ(decoded.size(), static_cast<std::size_t>(kWidth_px * kHeight_px * 3));
  const std::size_t centre = (kHeight_px / 2 * kWidth_px + kWidth_px / 2) * 3;
  EXPECT_NEAR(static_cast<unsigned char>(decoded[centre]), 200, kColourTolerance_levels);
  EXPECT_NEAR(static_cast<unsigned char>(decoded[centre + 1]), 100, kColourTolerance_levels);
  EXPECT_NEAR(static_cast<unsigned char>(decoded[centre + 2]), 50, kColourTolerance_levels);
}

TEST_F(VideoEncoderTest, EndsTheFileWhenDestroyedWithoutFinish) {
  if (!findExecutable("ffprobe")) {
    GTEST_SKIP() << "ffprobe is not installed";
  }
  const std::filesystem::path video = folder_ / "unfinished.mp4";
  {
    VideoEncoder encoder(video, kWidth_px, kHeight_px, kFps);
    for (int frame = 0; frame < 3; ++frame) {
      encoder.addFrame(solidFrame(10, 20, 30));
    }
  }
  EXPECT_EQ(probeVideo(video), "64,48,3");
}

TEST_F(VideoEncoderTest, RejectsBadSettingsAndPathsUpFront) {
  EXPECT_THROW(VideoEncoder(folder_ / "odd.mp4", 63, 48, kFps), std::invalid_argument);
  EXPECT_THROW(VideoEncoder(folder_ / "slow.mp4", 64, 48, 0), std::invalid_argument);
  EXPECT_THROW(VideoEncoder(folder_ / "clip.avi", 64, 48, kFps), std::invalid_argument);
  EXPECT_THROW(VideoEncoder(folder_ / "missing" / "clip.mp4", 64, 48, kFps), std::runtime_error);
}

TEST_F(VideoEncoderTest, RejectsFramesOfTheWrongSizeAndUseAfterFinish) {
  VideoEncoder encoder(folder_ / "sizes.mp4", kWidth_px, kHeight_px, kFps);
  EXPECT_THROW(encoder.addFrame(solidFrame(0, 0, 0, kWidth_px, kHeight_px - 2)),
               std::invalid_argument);
  encoder.addFrame(solidFrame(0, 0, 0));
  encoder.finish();
  EXPECT_NO_THROW(encoder.finish());
  EXPECT_THROW(encoder.addFrame(solidFrame(0, 0, 0)), std::runtime_error);
}

TEST_F(VideoEncoderTest, RefusesToFinishAVideoWithoutFrames) {
  VideoEncoder encoder(folder_ / "empty.mp4", kWidth_px, kHeight_px, kFps);
  EXPECT_THROW(encoder.finish(), std::runtime_error);
}

TEST_F(VideoEncoderTest, ReportsFfmpegsExitStatusAndStderrWhenItFails) {
  // An "ffmpeg" that reads nothing and fails at once. A 640 x 480 frame
  // (900 kB) cannot fit in the pipe, so the write meets a closed pipe: the
  // SIGPIPE must not end the test process.
  const std::filesystem::path bin = folder_ / "bin";
  std::filesystem::create_directories(bin);
  std::ofstream(bin / "ffmpeg") << "#!/bin/sh\necho 'fake ffmpeg: no encoder here' >&2\nexit 3\n";
  std::filesystem::permissions(bin / "ffmpeg", std::filesystem::perms::owner_all);
  const ScopedEnvironment path("PATH", bin.string());

  VideoEncoder encoder(folder_ / "fails.mp4", 640, 480, kFps);
  try {
    encoder.addFrame(solidFrame(1, 2, 3, 640, 480));
    encoder.finish();
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("fake ffmpeg: no encoder here"), std::string::npos) << message;
    EXPECT_NE(message.find("exited with status 3"), std::string::npos) << message;
  }
}

}  // namespace
}  // namespace rowsim::render
