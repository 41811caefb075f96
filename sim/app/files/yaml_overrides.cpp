#include "sim/app/files/yaml_overrides.hpp"

#include <map>

#include "sim/core/input_error.hpp"
#include "sim/scenario/load.hpp"
#include "sim/scenario/schema.hpp"

namespace rowsim::app {

std::string at(const std::filesystem::path& file, const YAML::Node& node) {
  if (node.Mark().line < 0) return file.string();
  return file.string() + ":" + std::to_string(node.Mark().line + 1);
}

const std::string& keyName(const std::filesystem::path& file, const YAML::Node& key_node) {
  if (!key_node.IsScalar()) throw InputError(at(file, key_node), "keys must be plain names");
  return key_node.Scalar();
}

void requireUniqueKeys(const std::filesystem::path& file, const YAML::Node& map,
                       const std::string& context) {
  std::map<std::string, int> lines;
  for (const auto& item : map) {
    const std::string& key = keyName(file, item.first);
    const auto [first, is_new] = lines.emplace(key, item.first.Mark().line + 1);
    if (!is_new) {
      throw InputError(at(file, item.first),
                       "key '" + key + "' is given twice " + context + " (first at line " +
                           std::to_string(first->second) + "); give each key once");
    }
  }
}

Setting setting(const std::filesystem::path& file, const YAML::Node& key_node,
                const YAML::Node& value) {
  const std::string& key = keyName(file, key_node);
  if (!scenario::findKey(key)) {
    throw InputError(at(file, key_node), "unknown scenario key '" + key + "' (see `rowsim keys`)");
  }
  if (!value.IsNull() && !value.IsScalar()) {
    throw InputError(at(file, value), "key '" + key + "' needs one value, not " +
                                          (value.IsSequence() ? "a list" : "a mapping"));
  }
  // A null value's mark is that of what follows it.
  return {key, at(file, key_node), value, value.IsNull() ? "null" : value.Scalar()};
}

Settings overrides(const std::filesystem::path& file, const YAML::Node& map,
                   const std::string& context) {
  if (!map.IsMap()) {
    throw InputError(at(file, map), "expected a mapping of scenario keys to values " + context);
  }
  requireUniqueKeys(file, map, context);
  Settings out;
  for (const auto& item : map) out.push_back(setting(file, item.first, item.second));
  return out;
}

std::string textOf(const std::filesystem::path& file, const YAML::Node& key_node,
                   const YAML::Node& value) {
  const std::string& key = key_node.Scalar();
  if (!value.IsScalar()) {
    throw InputError(at(file, value.IsNull() ? key_node : value),
                     "key '" + key + "' needs one text value");
  }
  const std::string problem = scenario::textProblem(value.Scalar());
  if (!problem.empty()) throw InputError(at(file, value), "key '" + key + "': the text " + problem);
  return value.Scalar();
}

}  // namespace rowsim::app
