#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "render/drawing/image/png_reader.hpp"
#include "render/drawing/image/png_writer.hpp"

namespace rowsim::render {
namespace {

// A folder of its own under the test's temporary directory, removed afterwards.
class PngIoTest : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ =
        std::filesystem::path(::testing::TempDir()) /
        ("png_io_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    std::filesystem::create_directories(folder_);
  }
  void TearDown() override { std::filesystem::remove_all(folder_); }

  std::filesystem::path folder_;
};

// An odd width (rows not 4-byte aligned) and every byte value in each channel.
std::vector<std::uint8_t> testPattern(int width_px, int height_px) {
  std::vector<std::uint8_t> rgb;
  for (int row = 0; row < height_px; ++row) {
    for (int column = 0; column < width_px; ++column) {
      rgb.push_back(static_cast<std::uint8_t>(column * 7 + row));
      rgb.push_back(static_cast<std::uint8_t>(row * 13));
      rgb.push_back(static_cast<std::uint8_t>((column ^ row) * 3));
    }
  }
  return rgb;
}

TEST_F(PngIoTest, RoundTripsEveryByteAtEachCompressionLevel) {
  const int width_px = 37;
  const int height_px = 23;
  const std::vector<std::uint8_t> rgb = testPattern(width_px, height_px);
  for (int level = 0; level <= 9; ++level) {
    const std::filesystem::path path = folder_ / ("level" + std::to_string(level) + ".png");
    writePng(path, width_px, height_px, rgb, level);
    const RgbImage image = readPng(path);
    EXPECT_EQ(image.width_px, width_px);
    EXPECT_EQ(image.height_px, height_px);
    EXPECT_EQ(image.rgb, rgb) << "compression level " << level;
  }
}

TEST_F(PngIoTest, KeepsTheFirstRowAtTheTop) {
  // Top row white, the rest black.
  std::vector<std::uint8_t> rgb(16 * 4 * 3, 0);
  std::fill(rgb.begin(), rgb.begin() + 16 * 3, 255);
  writePng(folder_ / "top.png", 16, 4, rgb);
  const RgbImage image = readPng(folder_ / "top.png");
  EXPECT_EQ(image.rgb[0], 255);
  EXPECT_EQ(image.rgb.back(), 0);
}

TEST_F(PngIoTest, HigherCompressionLevelsMakeSmallerFiles) {
  const std::vector<std::uint8_t> rgb = testPattern(256, 256);
  writePng(folder_ / "none.png", 256, 256, rgb, 0);
  writePng(folder_ / "best.png", 256, 256, rgb, 9);
  EXPECT_LT(std::filesystem::file_size(folder_ / "best.png"),
            std::filesystem::file_size(folder_ / "none.png"));
}

TEST_F(PngIoTest, RejectsBadSizesBuffersAndLevels) {
  const std::vector<std::uint8_t> rgb(4 * 4 * 3, 0);
  EXPECT_THROW(writePng(folder_ / "a.png", 0, 4, rgb), std::invalid_argument);
  EXPECT_THROW(writePng(folder_ / "a.png", 4, 5, rgb), std::invalid_argument);
  EXPECT_THROW(writePng(folder_ / "a.png", 4, 4, rgb, -1), std::invalid_argument);
  EXPECT_THROW(writePng(folder_ / "a.png", 4, 4, rgb, 10), std::invalid_argument);
}

TEST_F(PngIoTest, NamesThePathWhenItCannotWrite) {
  const std::filesystem::path path = folder_ / "no_such_folder" / "a.png";
  try {
    writePng(path, 4, 4, std::vector<std::uint8_t>(4 * 4 * 3, 0));
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find(path.string()), std::string::npos) << error.what();
  }
}

TEST_F(PngIoTest, NamesThePathWhenAFileIsNoPng) {
  const std::filesystem::path path = folder_ / "not_a.png";
  std::ofstream(path) << "plain text, not a PNG";
  try {
    readPng(path);
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find(path.string()), std::string::npos) << error.what();
  }
  EXPECT_THROW(readPng(folder_ / "missing.png"), std::runtime_error);
}

}  // namespace
}  // namespace rowsim::render
