#pragma once
// Scratch folders for tests: a folder of its own (removed afterwards), and a
// test fixture holding one per test with a way to write small input files
// into it.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <optional>
#include <string>

namespace rowsim::test {

// A fresh folder under the system's temporary folder, named after `name`
// and this process (so parallel test processes never share one), removed
// with everything in it when this goes.
class TempFolder {
 public:
  explicit TempFolder(const std::string& name)
      : path_(std::filesystem::temp_directory_path() /
              ("rowsim_" + name + "_" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempFolder() { std::filesystem::remove_all(path_); }
  TempFolder(const TempFolder&) = delete;
  TempFolder& operator=(const TempFolder&) = delete;

  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

// A fixture with a folder of its own per test, dir_.
class TempFolderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    folder_.emplace(std::string(info->test_suite_name()) + "_" + info->name());
    dir_ = folder_->path();
  }
  void TearDown() override { folder_.reset(); }

  // Writes `text` to the file at `relative` under dir_, making its folders.
  std::filesystem::path write(const std::filesystem::path& relative,
                              const std::string& text) const {
    const std::filesystem::path file = dir_ / relative;
    std::filesystem::create_directories(file.parent_path());
    std::ofstream(file) << text;
    return file;
  }

  std::filesystem::path dir_;

 private:
  std::optional<TempFolder> folder_;
};

}  // namespace rowsim::test
