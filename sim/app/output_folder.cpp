#include "sim/app/output_folder.hpp"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>
#include <string>
#include <system_error>

#include "sim/app/run_pipeline.hpp"
#include "sim/core/input_error.hpp"

namespace rowsim::app {
namespace {

namespace fs = std::filesystem;

std::string hostName() {
  char name[256] = {0};
  if (::gethostname(name, sizeof name - 1) != 0) return "localhost";
  return name;
}

std::string stagingPrefix(const fs::path& target) {
  return "." + target.filename().string() + ".partial-";
}

// Every entry below `folder`, relative, folders with a trailing '/'.
std::set<std::string> listEntries(const fs::path& folder) {
  std::set<std::string> entries;
  for (auto it = fs::recursive_directory_iterator(folder); it != fs::recursive_directory_iterator();
       ++it) {
    std::string name = it->path().lexically_relative(folder).generic_string();
    if (it->is_directory() && !it->is_symlink()) name += "/";
    entries.insert(name);
  }
  return entries;
}

// Why `target` may not be replaced, or "" when it may (or does not exist).
std::string whyNotReplaceable(const fs::path& target) {
  std::error_code ec;
  const fs::file_status status = fs::symlink_status(target, ec);
  if (ec || status.type() == fs::file_type::not_found) return "";
  if (status.type() == fs::file_type::symlink) {
    return "is a symbolic link; rowsim does not follow it to replace what it points to";
  }
  if (status.type() != fs::file_type::directory) return "exists and is not a folder";
  const fs::path marker = target / OutputFolder::markerName();
  if (fs::symlink_status(marker, ec).type() != fs::file_type::regular) {
    return "exists and is not a complete rowsim output folder (it has no " +
           std::string(OutputFolder::markerName()) + ")";
  }
  std::ifstream in(marker);
  const nlohmann::json manifest = nlohmann::json::parse(in, nullptr, false);
  if (!manifest.is_object() || !manifest["entries"].is_array()) {
    return "has an unreadable " + std::string(OutputFolder::markerName());
  }
  std::set<std::string> written;
  for (const auto& e : manifest["entries"]) {
    if (e.is_string()) written.insert(e.get<std::string>());
  }
  written.insert(OutputFolder::markerName());
  std::vector<std::string> open;
  for (const auto& e : manifest.value("open", nlohmann::json::array())) {
    if (e.is_string() && !e.get<std::string>().empty()) open.push_back(e.get<std::string>());
  }
  const auto inOpenFolder = [&open](const std::string& entry) {
    for (const std::string& folder : open) {
      if (entry.compare(0, folder.size(), folder) == 0) return true;  // the folder or within it
    }
    return false;
  };
  for (const std::string& entry : listEntries(target)) {
    if (written.count(entry) == 0 && !inOpenFolder(entry)) {
      return "holds '" + entry + "', which rowsim did not write there; move it away first";
    }
  }
  return "";
}

void refuseUnlessReplaceable(const fs::path& target) {
  const std::string why = whyNotReplaceable(target);
  if (!why.empty()) {
    throw InputError(target, "output folder " + why +
                                 "; name a new folder with --out, or remove this one yourself");
  }
}

}  // namespace

OutputFolder::OutputFolder(const fs::path& target, const std::string& kind)
    : target_(fs::absolute(target).lexically_normal()), kind_(kind) {
  if (target_.filename().empty()) target_ = target_.parent_path();
  if (target_ == target_.root_path()) throw InputError(target_, "cannot use / as an output folder");
  refuseUnlessReplaceable(target_);
  std::error_code ec;
  fs::create_directories(target_.parent_path(), ec);
  if (ec || !fs::is_directory(target_.parent_path())) {
    throw InputError(target_.parent_path(), "cannot create the output folder's parent: " +
                                                (ec ? ec.message() : "not a folder"));
  }
  removeStalePartials(target_);
  staging_ = target_.parent_path() /
             (stagingPrefix(target_) + hostName() + "." + std::to_string(::getpid()));
  if (!fs::create_directory(staging_, ec) || ec) {
    throw std::runtime_error(staging_.string() +
                             ": cannot create: " + (ec ? ec.message() : "it exists already"));
  }
}

OutputFolder::~OutputFolder() {
  if (committed_) return;
  std::error_code ec;
  fs::remove_all(staging_, ec);
}

bool OutputFolder::isComplete(const fs::path& folder) {
  std::error_code ec;
  return fs::symlink_status(folder, ec).type() == fs::file_type::directory &&
         fs::symlink_status(folder / markerName(), ec).type() == fs::file_type::regular;
}

void OutputFolder::removeStalePartials(const fs::path& target) {
  std::error_code ec;
  const std::string prefix = stagingPrefix(target) + hostName() + ".";
  for (const auto& entry : fs::directory_iterator(target.parent_path(), ec)) {
    std::string name = entry.path().filename().string();
    if (name.rfind(prefix, 0) != 0 || !entry.is_directory() || entry.is_symlink()) continue;
    std::string pid_text = name.substr(prefix.size());
    const std::string aside = ".old";
    if (pid_text.size() > aside.size() &&
        pid_text.compare(pid_text.size() - aside.size(), aside.size(), aside) == 0) {
      pid_text.resize(pid_text.size() - aside.size());
    }
    if (pid_text.empty() || pid_text.find_first_not_of("0123456789") != std::string::npos) continue;
    const long pid = std::stol(pid_text);
    const bool alive = ::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM;
    if (!alive || pid == ::getpid()) fs::remove_all(entry.path(), ec);
  }
}

namespace {

void writeMarker(const nlohmann::json& manifest, const fs::path& folder) {
  const fs::path marker = folder / OutputFolder::markerName();
  const fs::path partial = marker.string() + ".partial-" + std::to_string(::getpid());
  {
    std::ofstream out(partial);
    out << manifest.dump(1) << "\n";
    out.flush();
    if (!out) throw std::runtime_error(partial.string() + ": write failed");
  }
  fs::rename(partial, marker);  // a reader sees the older marker or the new one
}

nlohmann::json readMarker(const fs::path& folder) {
  std::ifstream in(folder / OutputFolder::markerName());
  nlohmann::json manifest = nlohmann::json::parse(in, nullptr, false);
  if (!manifest.is_object()) {
    throw InputError(folder, "not a rowsim output folder (no readable " +
                                 std::string(OutputFolder::markerName()) + ")");
  }
  return manifest;
}

}  // namespace

void OutputFolder::seal(const fs::path& folder) {
  nlohmann::json manifest = readMarker(folder);
  std::set<std::string> entries = listEntries(folder);
  entries.erase(markerName());
  manifest["entries"] = entries;
  manifest.erase("open");
  writeMarker(manifest, folder);
}

void OutputFolder::reopen(const fs::path& folder, const std::vector<std::string>& open_entries) {
  nlohmann::json manifest = readMarker(folder);
  std::set<std::string> open(open_entries.begin(), open_entries.end());
  for (const auto& e : manifest.value("open", nlohmann::json::array())) {
    if (e.is_string()) open.insert(e.get<std::string>());
  }
  manifest["open"] = open;
  writeMarker(manifest, folder);
}

void OutputFolder::commit(const std::vector<std::string>& open_entries) {
  nlohmann::json manifest;
  manifest["made_by"] = "rowsim " + rowsimVersion();
  manifest["kind"] = kind_;
  manifest["entries"] = listEntries(staging_);
  if (!open_entries.empty()) manifest["open"] = open_entries;
  writeMarker(manifest, staging_);
  // The target may have changed while the run went on.
  refuseUnlessReplaceable(target_);
  std::error_code ec;
  if (fs::symlink_status(target_, ec).type() == fs::file_type::not_found) {
    fs::rename(staging_, target_, ec);
    if (ec) throw std::runtime_error(target_.string() + ": cannot create: " + ec.message());
    committed_ = true;
    return;
  }
  // Swap old and new in one step; the older output is then at staging_.
  if (::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, target_.c_str(), RENAME_EXCHANGE) == 0) {
    committed_ = true;
    fs::remove_all(staging_, ec);
    return;
  }
  if (errno != EINVAL && errno != ENOSYS) {
    throw std::runtime_error(target_.string() + ": cannot replace: " + std::strerror(errno));
  }
  // A file system without atomic exchange: move the old folder aside first,
  // so a crash leaves the older output complete beside a partial one.
  const fs::path old = staging_.string() + ".old";
  fs::rename(target_, old, ec);
  if (ec) throw std::runtime_error(target_.string() + ": cannot replace: " + ec.message());
  fs::rename(staging_, target_, ec);
  if (ec) {
    std::error_code restore;
    fs::rename(old, target_, restore);  // keep the older run rather than none
    throw std::runtime_error(target_.string() + ": cannot create: " + ec.message());
  }
  committed_ = true;
  fs::remove_all(old, ec);
}

}  // namespace rowsim::app
