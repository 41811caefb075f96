#include "sim/app/files/spec_file.hpp"

#include <algorithm>
#include <sstream>

#include "sim/core/input_error.hpp"
#include "sim/scenario/load.hpp"

namespace rowsim::app {

SpecFileKey nameKey(const std::filesystem::path& file, const std::string& study,
                    const std::string& in_error, std::string& name, bool* named) {
  return {"name",
          {},
          "a text value",
          study + "'s name in its results (default: the file's stem)",
          "",
          [&file, in_error, &name, named](const YAML::Node& key, const YAML::Node& value) {
            name = textOf(file, key, value);
            const std::string problem = scenario::nameProblem(name);
            if (!problem.empty()) {
              throw InputError(at(file, value), "key 'name': '" + name + "' cannot name " +
                                                    in_error + ": " + problem);
            }
            if (named != nullptr) *named = true;
          }};
}

SpecFileKey descriptionKey(const std::filesystem::path& file) {
  return {"description",
          {},
          "a text value",
          "free text",
          "",
          [&file](const YAML::Node& key, const YAML::Node& value) { textOf(file, key, value); }};
}

SpecFileKey setKey(const std::filesystem::path& file, const std::string& meaning,
                   Settings& common) {
  return {"set",
          {},
          "`key: value` of scenario keys",
          meaning,
          "",
          [&file, &common](const YAML::Node&, const YAML::Node& value) {
            common = overrides(file, value, "in 'set'");
          }};
}

std::string specKeyList(const std::vector<SpecFileKey>& keys) {
  std::string list;
  for (std::size_t i = 0; i < keys.size(); ++i) {
    list += (i == 0 ? "" : i + 1 == keys.size() ? " or " : ", ") + keys[i].name;
  }
  return list;
}

void readSpecFile(const std::filesystem::path& file, const YAML::Node& root,
                  const std::vector<SpecFileKey>& keys, const std::string& expected) {
  if (!root.IsMap()) throw InputError(file, "expected " + expected);
  requireUniqueKeys(file, root, "at the top level");
  std::vector<bool> seen(keys.size(), false);
  for (const auto& item : root) {
    const std::string& name = keyName(file, item.first);
    const auto key = std::find_if(keys.begin(), keys.end(), [&](const SpecFileKey& k) {
      return k.name == name ||
             std::find(k.aliases.begin(), k.aliases.end(), name) != k.aliases.end();
    });
    if (key == keys.end()) {
      throw InputError(at(file, item.first),
                       "unknown key '" + name + "'; expected " + specKeyList(keys));
    }
    seen[static_cast<std::size_t>(key - keys.begin())] = true;
    key->read(item.first, item.second);
  }
  for (std::size_t i = 0; i < keys.size(); ++i) {
    if (!seen[i] && !keys[i].missing.empty()) {
      throw InputError(file, "missing '" + keys[i].name + "': " + keys[i].missing);
    }
  }
}

std::string specFileKeysMarkdown(const std::vector<SpecFileKey>& keys) {
  std::ostringstream md;
  md << "| key | takes | required | meaning |\n| --- | --- | --- | --- |\n";
  for (const SpecFileKey& k : keys) {
    std::string name = "`" + k.name + "`";
    for (const std::string& alias : k.aliases) name += " (or `" + alias + "`)";
    md << "| " << name << " | " << k.takes << " | " << (k.missing.empty() ? "no" : "yes") << " | "
       << k.meaning << " |\n";
  }
  return md.str();
}

}  // namespace rowsim::app
