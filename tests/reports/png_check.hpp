// Checks that a file is a real drawing: a PNG signature and enough bytes
// for a plot rather than an empty canvas, or an SVG document.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "test_output.hpp"

namespace rowsim::plot::test {

// A 1200 x 700 plot with axes, text and a curve compresses to tens of kB;
// a blank pngcairo canvas of that size is about 5 kB.
constexpr std::uintmax_t kMinPlotPngBytes = 10000;

inline ::testing::AssertionResult isPlotPng(const std::filesystem::path& path) {
  if (!std::filesystem::exists(path)) return ::testing::AssertionFailure() << path << " missing";
  const std::string bytes = readFile(path);
  const std::string signature = "\x89PNG\r\n\x1a\n";
  if (bytes.compare(0, signature.size(), signature) != 0) {
    return ::testing::AssertionFailure() << path << " lacks the PNG signature";
  }
  if (bytes.size() < kMinPlotPngBytes) {
    return ::testing::AssertionFailure() << path << " has only " << bytes.size() << " bytes";
  }
  return ::testing::AssertionSuccess();
}

inline ::testing::AssertionResult isSvg(const std::filesystem::path& path) {
  if (!std::filesystem::exists(path)) return ::testing::AssertionFailure() << path << " missing";
  const std::string text = readFile(path);
  if (text.find("<svg") == std::string::npos || text.find("</svg>") == std::string::npos) {
    return ::testing::AssertionFailure() << path << " is not a complete SVG document";
  }
  return ::testing::AssertionSuccess();
}

}  // namespace rowsim::plot::test
