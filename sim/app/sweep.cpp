#include "sim/app/sweep.hpp"

#include <algorithm>

#include <yaml-cpp/yaml.h>

#include "sim/core/input_error.hpp"
#include "sim/scenario/load.hpp"
#include "sim/scenario/schema.hpp"

namespace rowsim::app {
namespace {

std::string at(const std::filesystem::path& file, const YAML::Node& node) {
  return file.string() + ":" + std::to_string(node.Mark().line + 1);
}

std::string shortKey(const std::string& key) {
  const auto dot = key.rfind('.');
  return dot == std::string::npos ? key : key.substr(dot + 1);
}

std::vector<std::pair<std::string, std::string>> overrides(const std::filesystem::path& file,
                                                           const YAML::Node& map) {
  if (!map.IsMap()) throw InputError(at(file, map), "expected a mapping of scenario keys to values");
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& item : map) {
    const std::string key = item.first.as<std::string>();
    if (!scenario::findKey(key)) {
      throw InputError(at(file, item.first), "unknown scenario key '" + key + "' (see `rowsim keys`)");
    }
    if (!item.second.IsScalar()) throw InputError(at(file, item.second), "key '" + key + "' needs one value");
    out.emplace_back(key, item.second.Scalar());
  }
  return out;
}

}  // namespace

SweepSpec loadSweep(const std::filesystem::path& file) {
  const YAML::Node root = scenario::readYamlFile(file, "sweep");
  if (!root.IsMap()) throw InputError(file, "expected a mapping with base and grid and/or cases");
  SweepSpec spec;
  spec.source = std::filesystem::absolute(file);
  spec.name = file.stem().string();
  std::vector<std::pair<std::string, std::string>> common;
  std::vector<std::pair<std::string, std::vector<std::string>>> grid;
  std::vector<std::vector<std::pair<std::string, std::string>>> listed;
  for (const auto& item : root) {
    const std::string key = item.first.as<std::string>();
    if (key == "name") {
      spec.name = item.second.as<std::string>();
    } else if (key == "description") {
    } else if (key == "base") {
      spec.base = spec.source.parent_path() / item.second.as<std::string>();
    } else if (key == "set") {
      common = overrides(file, item.second);
    } else if (key == "grid") {
      if (!item.second.IsMap()) throw InputError(at(file, item.second), "grid: expected key: [values]");
      for (const auto& g : item.second) {
        const std::string k = g.first.as<std::string>();
        if (!scenario::findKey(k)) throw InputError(at(file, g.first), "unknown scenario key '" + k + "'");
        if (!g.second.IsSequence() || g.second.size() == 0) {
          throw InputError(at(file, g.second), "grid." + k + ": expected a list of values");
        }
        std::vector<std::string> values;
        for (const auto& v : g.second) values.push_back(v.Scalar());
        grid.emplace_back(k, values);
      }
    } else if (key == "cases") {
      if (!item.second.IsSequence()) throw InputError(at(file, item.second), "cases: expected a list");
      for (const auto& c : item.second) listed.push_back(overrides(file, c));
    } else {
      throw InputError(at(file, item.first),
                       "unknown key '" + key + "'; expected name, description, base, set, grid or cases");
    }
  }
  if (spec.base.empty()) throw InputError(file, "missing 'base': the scenario the cases start from");
  const scenario::Scenario base = scenario::loadScenario(spec.base);

  // Every combination of the grid, then every listed case on top of each
  // (or the listed cases alone).
  std::vector<std::vector<std::pair<std::string, std::string>>> combos{{}};
  for (const auto& [k, values] : grid) {
    spec.swept_keys.push_back(k);
    std::vector<std::vector<std::pair<std::string, std::string>>> next;
    for (const auto& combo : combos) {
      for (const auto& v : values) {
        auto c = combo;
        c.emplace_back(k, v);
        next.push_back(c);
      }
    }
    combos = next;
  }
  if (!listed.empty()) {
    std::vector<std::vector<std::pair<std::string, std::string>>> next;
    for (const auto& combo : combos) {
      for (const auto& l : listed) {
        auto c = combo;
        c.insert(c.end(), l.begin(), l.end());
        next.push_back(c);
      }
    }
    combos = next;
    for (const auto& l : listed) {
      for (const auto& [k, v] : l) {
        if (std::find(spec.swept_keys.begin(), spec.swept_keys.end(), k) == spec.swept_keys.end()) {
          spec.swept_keys.push_back(k);
        }
      }
    }
  }
  for (const auto& combo : combos) {
    SweepCase c;
    for (const auto& kv : common) c.sets.push_back(kv);
    for (const auto& [k, v] : combo) {
      c.sets.emplace_back(k, v);
      c.label += (c.label.empty() ? "" : ",") + shortKey(k) + "=" + v;
    }
    if (c.label.empty()) c.label = "base";
    // Check the case now, so a bad value is an error before anything runs.
    scenario::Scenario check = base;
    for (const auto& [k, v] : c.sets) scenario::applyOverride(check, k + "=" + v, spec.source.string());
    scenario::validateScenario(check);
    spec.cases.push_back(c);
  }
  return spec;
}

}  // namespace rowsim::app
