#include "sim/app/files/output_folder.hpp"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <regex>
#include <set>
#include <stdexcept>
#include <string>
#include <system_error>

#include "sim/app/files/version.hpp"
#include "sim/core/input_error.hpp"

namespace rowsim::app {
namespace {

namespace fs = std::filesystem;

// A proof or marker is a few hundred bytes; anything far larger is not one.
constexpr std::uintmax_t kMaxBookkeepingFileBytes = 1 << 20;

std::string hostName() {
  char name[256] = {0};
  if (::gethostname(name, sizeof name - 1) != 0) return "localhost";
  return name;
}

std::string stagingPrefix(const fs::path& target) {
  return "." + target.filename().string() + ".partial-";
}

// The JSON object in `file` (a regular file, not a link), or null.
nlohmann::json readBookkeeping(const fs::path& file) {
  std::error_code ec;
  if (fs::symlink_status(file, ec).type() != fs::file_type::regular) return nullptr;
  if (fs::file_size(file, ec) > kMaxBookkeepingFileBytes || ec) return nullptr;
  std::ifstream in(file);
  nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  return j.is_object() ? j : nlohmann::json(nullptr);
}

void writeJsonFile(const nlohmann::json& json, const fs::path& file) {
  const fs::path partial = file.string() + ".partial-" + std::to_string(::getpid());
  {
    std::ofstream out(partial);
    out << json.dump(1) << "\n";
    out.flush();
    if (!out) {
      std::error_code ec;
      fs::remove(partial, ec);
      throw std::runtime_error(partial.string() + ": write failed");
    }
  }
  fs::rename(partial, file);  // a reader sees the older file or the new one
}

// The process named by the proof in `folder`, when that proof names this
// very folder on this host; 0 otherwise (the folder is not provably ours).
pid_t provenStagingProcess(const fs::path& folder) {
  const nlohmann::json proof = readBookkeeping(folder / OutputFolder::stagingProofName());
  if (!proof.is_object()) return 0;
  const auto& name = proof["staging"];
  const auto& host = proof["host"];
  const auto& pid = proof["pid"];
  if (!name.is_string() || name.get<std::string>() != folder.filename().string()) return 0;
  if (!host.is_string() || host.get<std::string>() != hostName()) return 0;
  if (!pid.is_number_integer()) return 0;
  const long long value = pid.get<long long>();
  return value > 0 && value <= INT_MAX ? static_cast<pid_t>(value) : 0;
}

void writeProofNaming(const fs::path& folder, const std::string& staging_name) {
  writeJsonFile({{"staging", staging_name}, {"host", hostName()}, {"pid", ::getpid()}},
                folder / OutputFolder::stagingProofName());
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

bool matchesAny(const std::vector<std::regex>& patterns, const std::string& name) {
  for (const std::regex& p : patterns) {
    if (std::regex_match(name, p)) return true;
  }
  return false;
}

struct OpenRule {
  std::string name;  // "cases/"
  std::vector<std::regex> outputs;
  std::vector<std::regex> files;
};

nlohmann::json openToJson(const std::vector<OpenFolder>& open) {
  nlohmann::json j = nlohmann::json::array();
  for (const OpenFolder& f : open) {
    j.push_back({{"folder", f.name}, {"outputs", f.outputs}, {"files", f.files}});
  }
  return j;
}

// The marker's open folders. An older marker lists only their names: its
// folders then accept nothing (a stranger cannot be told from a task's file).
std::vector<OpenRule> openRules(const nlohmann::json& manifest) {
  std::vector<OpenRule> rules;
  const auto patterns = [](const nlohmann::json& list) {
    std::vector<std::regex> out;
    if (!list.is_array()) return out;
    for (const auto& p : list) {
      if (!p.is_string()) continue;
      try {
        out.emplace_back(p.get<std::string>(), std::regex::ECMAScript);
      } catch (const std::regex_error&) {
        // An unreadable pattern accepts nothing.
      }
    }
    return out;
  };
  for (const auto& e : manifest.value("open", nlohmann::json::array())) {
    OpenRule rule;
    if (e.is_string()) {
      rule.name = e.get<std::string>();
    } else if (e.is_object() && e["folder"].is_string()) {
      rule.name = e["folder"].get<std::string>();
      rule.outputs = patterns(e["outputs"]);
      rule.files = patterns(e["files"]);
    }
    if (!rule.name.empty() && rule.name.back() == '/') rules.push_back(std::move(rule));
  }
  return rules;
}

std::vector<std::string> strangersIn(const fs::path& folder, const nlohmann::json& manifest);

// The entries of a nested output folder that its own marker does not list;
// nullopt when it is no rowsim output folder at all.
std::optional<std::set<std::string>> strangersOfOutput(const fs::path& folder) {
  const nlohmann::json manifest = readBookkeeping(folder / OutputFolder::markerName());
  if (!manifest.is_object() || !manifest["entries"].is_array()) return std::nullopt;
  const std::vector<std::string> found = strangersIn(folder, manifest);
  return std::set<std::string>(found.begin(), found.end());
}

// What lies below `folder` that rowsim did not write there, by its marker:
// neither listed, nor a task's entry in an open folder.
std::vector<std::string> strangersIn(const fs::path& folder, const nlohmann::json& manifest) {
  std::set<std::string> written{OutputFolder::markerName(), OutputFolder::stagingProofName()};
  for (const auto& e : manifest["entries"]) {
    if (e.is_string()) written.insert(e.get<std::string>());
  }
  const std::vector<OpenRule> rules = openRules(manifest);
  std::map<std::string, std::optional<std::set<std::string>>> nested;  // "cases/001/" -> strangers
  std::map<std::string, bool> staging;                                 // "cases/.x.partial-…/"
  std::vector<std::string> strangers;
  for (const std::string& entry : listEntries(folder)) {
    if (written.count(entry) != 0) continue;
    const OpenRule* rule = nullptr;
    for (const OpenRule& r : rules) {
      if (entry.size() > r.name.size() && entry.compare(0, r.name.size(), r.name) == 0) rule = &r;
    }
    if (rule == nullptr) {
      strangers.push_back(entry);
      continue;
    }
    const std::string below = entry.substr(rule->name.size());
    const std::size_t slash = below.find('/');
    const std::string first = below.substr(0, slash);
    const fs::path path = folder / rule->name / first;
    bool ours = false;
    if (slash == std::string::npos) {
      std::error_code ec;
      ours = matchesAny(rule->files, first) &&
             fs::symlink_status(path, ec).type() == fs::file_type::regular;
    } else {
      const std::string key = rule->name + first + "/";
      const std::string inner = below.substr(slash + 1);
      if (matchesAny(rule->outputs, first)) {
        auto it = nested.find(key);
        if (it == nested.end()) it = nested.emplace(key, strangersOfOutput(path)).first;
        ours = it->second.has_value() && (inner.empty() || it->second->count(inner) == 0);
      }
      if (!ours) {
        auto it = staging.find(key);
        if (it == staging.end()) it = staging.emplace(key, provenStagingProcess(path) != 0).first;
        ours = it->second;
      }
    }
    if (!ours) strangers.push_back(entry);
  }
  return strangers;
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
  const nlohmann::json manifest = readBookkeeping(marker);
  if (!manifest.is_object() || !manifest["entries"].is_array()) {
    return "has an unreadable " + std::string(OutputFolder::markerName());
  }
  const std::vector<std::string> strangers = strangersIn(target, manifest);
  if (!strangers.empty()) {
    return "holds '" + strangers.front() +
           "', which rowsim did not write there; move it away first";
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

bool processIsGone(pid_t pid) { return ::kill(pid, 0) != 0 && errno != EPERM; }

bool endsWith(const std::string& text, const std::string& end) {
  return text.size() >= end.size() && text.compare(text.size() - end.size(), end.size(), end) == 0;
}

// The suffix of an older output moved aside on a file system without
// atomic exchange.
const std::string kAside = ".old";

}  // namespace

OutputFolder::OutputFolder(const fs::path& target, const std::string& kind)
    : target_(fs::absolute(target).lexically_normal()), kind_(kind) {
  if (target_.filename().empty()) target_ = target_.parent_path();
  if (target_ == target_.root_path()) throw InputError(target_, "cannot use / as an output folder");
  refuseUnlessReplaceable(target_);
  std::error_code ec;
  for (fs::path p = target_.parent_path(); !p.empty() && p != p.root_path(); p = p.parent_path()) {
    if (fs::symlink_status(p, ec).type() != fs::file_type::not_found) break;
    created_parents_.push_back(p);  // deepest first
  }
  fs::create_directories(target_.parent_path(), ec);
  if (ec || !fs::is_directory(target_.parent_path())) {
    removeCreatedParents();
    throw InputError(target_.parent_path(), "cannot create the output folder's parent: " +
                                                (ec ? ec.message() : "not a folder"));
  }
  removeStalePartials(target_);
  staging_ = target_.parent_path() /
             (stagingPrefix(target_) + hostName() + "." + std::to_string(::getpid()));
  if (!fs::create_directory(staging_, ec) || ec) {
    removeCreatedParents();
    throw std::runtime_error(staging_.string() +
                             ": cannot create: " + (ec ? ec.message() : "it exists already"));
  }
  try {
    writeStagingProof(staging_);
  } catch (...) {
    fs::remove_all(staging_, ec);
    removeCreatedParents();
    throw;
  }
}

OutputFolder::~OutputFolder() {
  if (committed_) return;
  std::error_code ec;
  fs::remove_all(staging_, ec);
  removeCreatedParents();
}

void OutputFolder::removeCreatedParents() noexcept {
  std::error_code ec;
  for (const fs::path& p : created_parents_) {
    if (!fs::remove(p, ec) || ec) break;  // no longer empty: something else uses it now
  }
  created_parents_.clear();
}

void OutputFolder::writeStagingProof(const fs::path& folder) {
  writeProofNaming(folder, folder.filename().string());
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
    const fs::path path = entry.path();
    if (path.filename().string().rfind(prefix, 0) != 0) continue;
    if (fs::symlink_status(path, ec).type() != fs::file_type::directory) continue;
    const pid_t pid = provenStagingProcess(path);
    if (pid == 0 || (pid != ::getpid() && !processIsGone(pid))) continue;
    if (endsWith(path.filename().string(), kAside) &&
        fs::symlink_status(target, ec).type() == fs::file_type::not_found) {
      // The older output, moved aside by a run that died before its new
      // output took its place: it is still the latest complete one.
      fs::remove(path / stagingProofName(), ec);
      fs::rename(path, target, ec);
      continue;
    }
    fs::remove_all(path, ec);
  }
}

namespace {

nlohmann::json readMarker(const fs::path& folder) {
  nlohmann::json manifest = readBookkeeping(folder / OutputFolder::markerName());
  if (!manifest.is_object()) {
    throw InputError(folder, "not a rowsim output folder (no readable " +
                                 std::string(OutputFolder::markerName()) + ")");
  }
  if (!manifest["entries"].is_array()) manifest["entries"] = nlohmann::json::array();
  return manifest;
}

}  // namespace

std::vector<std::string> OutputFolder::seal(const fs::path& folder,
                                            const std::vector<std::string>& added) {
  nlohmann::json manifest = readMarker(folder);
  for (const std::string& name : added) {
    const fs::path path = folder / name;
    std::error_code ec;
    if (fs::symlink_status(path, ec).type() != fs::file_type::directory) {
      manifest["entries"].push_back(name);
      continue;
    }
    manifest["entries"].push_back(name + "/");
    for (const std::string& inner : listEntries(path))
      manifest["entries"].push_back(name + "/" + inner);
  }
  const std::vector<std::string> strangers = strangersIn(folder, manifest);
  std::set<std::string> entries = listEntries(folder);
  entries.erase(markerName());
  entries.erase(stagingProofName());
  for (const std::string& s : strangers) entries.erase(s);
  manifest["entries"] = entries;
  manifest.erase("open");
  writeJsonFile(manifest, folder / markerName());
  return strangers;
}

void OutputFolder::reopen(const fs::path& folder, const std::vector<OpenFolder>& open) {
  nlohmann::json manifest = readMarker(folder);
  nlohmann::json rules = openToJson(open);
  std::set<std::string> named;
  for (const OpenFolder& f : open) named.insert(f.name);
  for (const auto& e : manifest.value("open", nlohmann::json::array())) {
    const bool object = e.is_object() && e["folder"].is_string();
    if (object && named.count(e["folder"].get<std::string>()) == 0) rules.push_back(e);
  }
  manifest["open"] = rules;
  writeJsonFile(manifest, folder / markerName());
}

void OutputFolder::commit(const std::vector<OpenFolder>& open) {
  nlohmann::json manifest;
  manifest["made_by"] = "rowsim " + rowsimVersion();
  manifest["kind"] = kind_;
  std::set<std::string> entries = listEntries(staging_);
  entries.erase(stagingProofName());
  manifest["entries"] = entries;
  if (!open.empty()) manifest["open"] = openToJson(open);
  writeJsonFile(manifest, staging_ / markerName());
  // The target may have changed while the run went on.
  refuseUnlessReplaceable(target_);
  std::error_code ec;
  const fs::path new_proof = target_ / stagingProofName();
  if (fs::symlink_status(target_, ec).type() == fs::file_type::not_found) {
    fs::rename(staging_, target_, ec);
    if (ec) throw std::runtime_error(target_.string() + ": cannot create: " + ec.message());
    committed_ = true;
    fs::remove(new_proof, ec);
    return;
  }
  // The older output is made provably rowsim's under the name it is about
  // to take (a crash between here and its removal leaves it to the next
  // run's clean-up), then swapped with the new one in one step.
  writeProofNaming(target_, staging_.filename().string());
  if (::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, target_.c_str(), RENAME_EXCHANGE) == 0) {
    committed_ = true;
    fs::remove(new_proof, ec);
    fs::remove_all(staging_, ec);
    return;
  }
  const int exchange_errno = errno;
  if (exchange_errno != EINVAL && exchange_errno != ENOSYS) {
    fs::remove(new_proof, ec);  // the older output as it was
    throw std::runtime_error(target_.string() +
                             ": cannot replace: " + std::strerror(exchange_errno));
  }
  // A file system without atomic exchange: move the old folder aside first,
  // so a crash leaves the older output complete beside a partial one (and
  // the next run puts it back).
  const fs::path old = staging_.string() + kAside;
  writeProofNaming(target_, old.filename().string());
  fs::rename(target_, old, ec);
  if (ec) {
    std::error_code restore;
    fs::remove(new_proof, restore);
    throw std::runtime_error(target_.string() + ": cannot replace: " + ec.message());
  }
  fs::rename(staging_, target_, ec);
  if (ec) {
    std::error_code restore;
    fs::rename(old, target_, restore);  // keep the older run rather than none
    fs::remove(new_proof, restore);
    throw std::runtime_error(target_.string() + ": cannot create: " + ec.message());
  }
  committed_ = true;
  fs::remove(new_proof, ec);
  fs::remove_all(old, ec);
}

}  // namespace rowsim::app
