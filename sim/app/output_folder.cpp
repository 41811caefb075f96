#include "sim/app/output_folder.hpp"

#include <unistd.h>

#include <stdexcept>
#include <string>
#include <system_error>

namespace rowsim::app {

OutputFolder::OutputFolder(const std::filesystem::path& target)
    : target_(std::filesystem::absolute(target).lexically_normal()) {
  if (target_.filename().empty()) target_ = target_.parent_path();
  std::error_code ec;
  std::filesystem::create_directories(target_.parent_path(), ec);
  if (ec) throw std::runtime_error(target_.parent_path().string() + ": cannot create: " + ec.message());
  staging_ = target_.parent_path() /
             ("." + target_.filename().string() + ".partial-" + std::to_string(::getpid()));
  std::filesystem::remove_all(staging_, ec);
  if (!std::filesystem::create_directory(staging_, ec) || ec) {
    throw std::runtime_error(staging_.string() + ": cannot create: " + ec.message());
  }
}

OutputFolder::~OutputFolder() {
  if (committed_) return;
  std::error_code ec;
  std::filesystem::remove_all(staging_, ec);
}

void OutputFolder::commit() {
  std::error_code ec;
  if (std::filesystem::exists(target_)) {
    // Move the old folder aside first, so a crash never leaves a mix.
    const std::filesystem::path old = staging_.string() + ".old";
    std::filesystem::rename(target_, old, ec);
    if (ec) throw std::runtime_error(target_.string() + ": cannot replace: " + ec.message());
    std::filesystem::rename(staging_, target_, ec);
    if (ec) {
      std::error_code restore;
      std::filesystem::rename(old, target_, restore);  // keep the older run rather than none
      throw std::runtime_error(target_.string() + ": cannot create: " + ec.message());
    }
    std::filesystem::remove_all(old);
  } else {
    std::filesystem::rename(staging_, target_, ec);
  }
  if (ec) throw std::runtime_error(target_.string() + ": cannot create: " + ec.message());
  committed_ = true;
}

}  // namespace rowsim::app
