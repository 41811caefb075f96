#pragma once
// Reading the files that hold scenario overrides beside keys of their own
// (sweep files, tune files): every error names the file and line.

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <string>
#include <vector>

namespace rowsim::app {

// One override as the file gives it: the value's node for the typed check
// and its exact text, which is what a case runs and what its tables show.
struct Setting {
  std::string key;
  std::string key_at;  // "file:line" of the key
  YAML::Node value;
  std::string text;
};
using Settings = std::vector<Setting>;

// "file:line" of a node, or the file alone.
std::string at(const std::filesystem::path& file, const YAML::Node& node);

// A mapping key's name; InputError unless it is plain text.
const std::string& keyName(const std::filesystem::path& file, const YAML::Node& key_node);

// yaml-cpp keeps both of two equal keys in a mapping; these files mean one.
// `context` says where ("in 'grid'").
void requireUniqueKeys(const std::filesystem::path& file, const YAML::Node& map,
                       const std::string& context);

// A scenario key with one value (not yet checked against its type).
Setting setting(const std::filesystem::path& file, const YAML::Node& key_node,
                const YAML::Node& value);

// A mapping of scenario keys to values.
Settings overrides(const std::filesystem::path& file, const YAML::Node& map,
                   const std::string& context);

// The text of one of the file's own keys (name, description, base).
std::string textOf(const std::filesystem::path& file, const YAML::Node& key_node,
                   const YAML::Node& value);

}  // namespace rowsim::app
