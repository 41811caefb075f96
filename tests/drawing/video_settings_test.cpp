#include "render/drawing/video/video_settings.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <stdexcept>

#include "sim/process/executable_search.hpp"
#include "tests/support/scoped_environment.hpp"

namespace rowsim::render {
namespace {

TEST(ValidateVideoSettings, AcceptsEvenSizesAndFrameRatesInRange) {
  if (!findExecutable("ffmpeg")) {
    GTEST_SKIP() << "ffmpeg is not installed";
  }
  EXPECT_NO_THROW(validateVideoSettings(1280, 720, 30));
  EXPECT_NO_THROW(validateVideoSettings(2, 2, kMinVideoFps));
  EXPECT_NO_THROW(validateVideoSettings(1920, 1080, kMaxVideoFps));
}

TEST(ValidateVideoSettings, RejectsZeroOrOddSizesAndFrameRatesOutOfRange) {
  EXPECT_THROW(validateVideoSettings(0, 720, 30), std::invalid_argument);
  EXPECT_THROW(validateVideoSettings(1280, -720, 30), std::invalid_argument);
  EXPECT_THROW(validateVideoSettings(1281, 720, 30), std::invalid_argument);
  EXPECT_THROW(validateVideoSettings(1280, 719, 30), std::invalid_argument);
  EXPECT_THROW(validateVideoSettings(1280, 720, 0), std::invalid_argument);
  EXPECT_THROW(validateVideoSettings(1280, 720, kMaxVideoFps + 1), std::invalid_argument);
}

TEST(ValidateVideoSettings, ReportsAMissingFfmpegBeforeARun) {
  // A PATH holding no ffmpeg: an empty folder of the test's own.
  const std::filesystem::path empty =
      std::filesystem::path(::testing::TempDir()) / "no_ffmpeg_here";
  std::filesystem::create_directories(empty);
  const ScopedEnvironment path("PATH", empty.string());
  EXPECT_THROW(validateVideoSettings(1280, 720, 30), std::runtime_error);
}

}  // namespace
}  // namespace rowsim::render
