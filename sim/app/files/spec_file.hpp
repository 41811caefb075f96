#pragma once
// The top-level keys of a study's spec file (a sweep, a tune): one table a
// kind of file, which reads the file, names its keys in errors and writes
// their docs (`rowsim keys sweep`, `rowsim keys tune`), as the scenario's
// key table does for scenarios.

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "sim/app/files/yaml_overrides.hpp"

namespace rowsim::app {

struct SpecFileKey {
  std::string name;                  // the key as a file writes it
  std::vector<std::string> aliases;  // other spellings it accepts ("scenario")
  std::string takes;                 // what its value is, for the docs
  std::string meaning;               // one line, for the docs
  // What a file without it lacks, completing "missing 'name': ..."; empty:
  // the key is optional.
  std::string missing;
  // Reads the key's value (its key node for "file:line" of the key).
  std::function<void(const YAML::Node& key_node, const YAML::Node& value)> read;
};

// The keys every study's file has. `name`: the study's name in its results,
// checked as a name (`study` names it in the docs, "the sweep"; `in_error`
// in the error, "the sweep" or "it"); *named, if given, is set when the file
// names it. `description`: free text. `set`: the overrides of every run,
// `meaning` for the docs.
SpecFileKey nameKey(const std::filesystem::path& file, const std::string& study,
                    const std::string& in_error, std::string& name, bool* named = nullptr);
SpecFileKey descriptionKey(const std::filesystem::path& file);
SpecFileKey setKey(const std::filesystem::path& file, const std::string& meaning, Settings& common);

// Reads `root` (a spec file's parsed top level) as a mapping of `keys`, each
// at most once, in file order. InputError naming the file (and line) for a
// top level that is not a mapping (`expected` says what it should hold), a
// repeated key, an unknown key (naming every known one) or a missing
// required one, as well as anything a key's reader throws.
void readSpecFile(const std::filesystem::path& file, const YAML::Node& root,
                  const std::vector<SpecFileKey>& keys, const std::string& expected);

// "a, b or c": the keys' names as an error lists them.
std::string specKeyList(const std::vector<SpecFileKey>& keys);

// The keys as a Markdown table: key, takes, required, meaning.
std::string specFileKeysMarkdown(const std::vector<SpecFileKey>& keys);

}  // namespace rowsim::app
