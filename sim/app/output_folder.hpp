#pragma once
// A run's output folder appears whole or not at all: files are written into
// a staging folder beside it, which replaces the target only once every
// file is complete. A failed run leaves no folder that looks complete.

#include <filesystem>

namespace rowsim::app {

class OutputFolder {
 public:
  explicit OutputFolder(const std::filesystem::path& target);
  ~OutputFolder();  // removes the staging folder unless committed
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

  const std::filesystem::path& staging() const { return staging_; }
  const std::filesystem::path& target() const { return target_; }
  // Moves the staging folder into place (replacing an older run's folder).
  void commit();

 private:
  std::filesystem::path target_;
  std::filesystem::path staging_;
  bool committed_ = false;
};

}  // namespace rowsim::app
