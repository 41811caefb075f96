#include "sim/app/studies/sweep.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <limits>
#include <map>

#include "sim/app/files/spec_file.hpp"
#include "sim/app/files/yaml_overrides.hpp"
#include "sim/core/input_error.hpp"
#include "sim/scenario/load.hpp"
#include "sim/scenario/schema.hpp"

namespace rowsim::app {
namespace {

struct GridKey {
  std::string key;
  std::string key_at;  // "file:line" of the key
  Settings values;
};

std::string shortKey(const std::string& key) {
  const auto dot = key.rfind('.');
  return dot == std::string::npos ? key : key.substr(dot + 1);
}

// The number of cases, saturated at the largest size_t.
std::size_t caseCount(const std::vector<GridKey>& grid, std::size_t listed) {
  std::size_t count = 1;
  auto times = [&count](std::size_t n) {
    count = n != 0 && count > std::numeric_limits<std::size_t>::max() / n
                ? std::numeric_limits<std::size_t>::max()
                : count * n;
  };
  for (const GridKey& g : grid) times(g.values.size());
  if (listed != 0) times(listed);
  return count;
}

// What a sweep file's keys fill in as it is read.
struct SweepReading {
  SweepSpec spec;
  bool named = false;
  Settings common;
  std::vector<GridKey> grid;
  std::vector<Settings> listed;
};

std::vector<SpecFileKey> sweepFileKeys(const std::filesystem::path& file, SweepReading& r) {
  return {
      nameKey(file, "the sweep", "the sweep", r.spec.name, &r.named),
      descriptionKey(file),
      {"base",
       {},
       "a scenario file, relative to this file",
       "the scenario every case starts from",
       "the scenario the cases start from",
       [&file, &r](const YAML::Node& key, const YAML::Node& value) {
         r.spec.base = r.spec.source.parent_path() / textOf(file, key, value);
       }},
      setKey(file, "overrides for every case", r.common),
      {"grid",
       {},
       "`key: [values]` of scenario keys",
       "every combination of the values",
       "",
       [&file, &r](const YAML::Node&, const YAML::Node& value) {
         if (!value.IsMap()) throw InputError(at(file, value), "grid: expected key: [values]");
         requireUniqueKeys(file, value, "in 'grid'");
         for (const auto& g : value) {
           const std::string& k = keyName(file, g.first);
           if (!g.second.IsSequence() || g.second.size() == 0) {
             throw InputError(at(file, g.second.IsNull() ? g.first : g.second),
                              "grid." + k + ": expected a list of values");
           }
           GridKey entry{k, at(file, g.first), {}};
           for (const auto& v : g.second) entry.values.push_back(setting(file, g.first, v));
           r.grid.push_back(entry);
         }
       }},
      {"cases",
       {},
       "a list of `key: value` maps",
       "cases of their own (on top of each grid point)",
       "",
       [&file, &r](const YAML::Node&, const YAML::Node& value) {
         if (!value.IsSequence()) throw InputError(at(file, value), "cases: expected a list");
         for (const auto& c : value) {
           r.listed.push_back(overrides(file, c, "in case " + std::to_string(r.listed.size() + 1)));
         }
       }},
  };
}

}  // namespace

std::string sweepFileKeysMarkdown() {
  SweepReading unused;
  return specFileKeysMarkdown(sweepFileKeys({}, unused));
}

SweepSpec loadSweep(const std::filesystem::path& file, std::size_t max_cases) {
  const YAML::Node root = scenario::readYamlFile(file, "sweep");
  SweepReading r;
  r.spec.source = std::filesystem::absolute(file);
  r.spec.name = file.stem().string();
  readSpecFile(file, root, sweepFileKeys(file, r), "a mapping with base and grid and/or cases");
  SweepSpec& spec = r.spec;
  const Settings& common = r.common;
  const std::vector<GridKey>& grid = r.grid;
  const std::vector<Settings>& listed = r.listed;
  if (!r.named) {
    const std::string problem = scenario::nameProblem(spec.name);
    if (!problem.empty()) {
      throw InputError(file, "the sweep is named after its file, but '" + spec.name +
                                 "' cannot name it: " + problem + "; add a `name:` key");
    }
  }
  // A key in set and grid, or in grid and a case, would have one of its
  // values silently replaced in every case it meets the other.
  for (const GridKey& g : grid) {
    for (const Setting& c : common) {
      if (c.key == g.key) {
        throw InputError(g.key_at,
                         "key '" + g.key + "' is in both 'set' and 'grid'; give it in one");
      }
    }
    for (std::size_t i = 0; i < listed.size(); ++i) {
      for (const Setting& c : listed[i]) {
        if (c.key == g.key) {
          throw InputError(c.key_at, "key '" + c.key + "' is in both 'grid' and case " +
                                         std::to_string(i + 1) + "; give it in one");
        }
      }
    }
  }
  const std::size_t count = caseCount(grid, listed.size());
  if (count > max_cases) {
    const std::string shown = count == std::numeric_limits<std::size_t>::max()
                                  ? "more than " + std::to_string(count)
                                  : std::to_string(count);
    throw InputError(file, "the sweep has " + shown + " cases, more than the limit of " +
                               std::to_string(max_cases) + "; pass --max-cases " + shown +
                               " to run them all");
  }
  const scenario::Scenario base = scenario::loadScenario(spec.base);

  // Every value read as its key's type from its YAML node, with its line.
  scenario::Scenario probe = base;
  auto checkValue = [&](const Setting& s) {
    scenario::applyValue(probe, s.key, s.value, s.value.IsNull() ? s.key_at : at(file, s.value));
  };
  std::for_each(common.begin(), common.end(), checkValue);
  for (const GridKey& g : grid) std::for_each(g.values.begin(), g.values.end(), checkValue);
  for (const Settings& l : listed) std::for_each(l.begin(), l.end(), checkValue);

  // Every combination of the grid, then every listed case on top of each
  // (or the listed cases alone).
  std::vector<Settings> combos{{}};
  for (const GridKey& g : grid) {
    spec.swept_keys.push_back(g.key);
    std::vector<Settings> next;
    for (const auto& combo : combos) {
      for (const Setting& v : g.values) {
        auto c = combo;
        c.push_back(v);
        next.push_back(c);
      }
    }
    combos = next;
  }
  if (!listed.empty()) {
    std::vector<Settings> next;
    for (const auto& combo : combos) {
      for (const auto& l : listed) {
        auto c = combo;
        c.insert(c.end(), l.begin(), l.end());
        next.push_back(c);
      }
    }
    combos = next;
    for (const auto& l : listed) {
      for (const Setting& s : l) {
        if (std::find(spec.swept_keys.begin(), spec.swept_keys.end(), s.key) ==
            spec.swept_keys.end()) {
          spec.swept_keys.push_back(s.key);
        }
      }
    }
  }
  for (const auto& combo : combos) {
    SweepCase c;
    for (const Setting& s : common) c.sets.emplace_back(s.key, s.text);
    for (const Setting& s : combo) {
      c.sets.emplace_back(s.key, s.text);
      c.label += (c.label.empty() ? "" : ",") + shortKey(s.key) + "=" + s.text;
    }
    if (c.label.empty()) c.label = "base";
    // The case as `rowsim run --set` will make it, checked before anything runs.
    const std::string where =
        file.string() + ": case " + std::to_string(spec.cases.size() + 1) + " (" + c.label + ")";
    scenario::Scenario check = base;
    try {
      for (const auto& [k, v] : c.sets) scenario::applyOverride(check, k + "=" + v, "--set " + k);
      scenario::validateScenario(check);
    } catch (const InputError& e) {
      throw InputError(where, e.what());
    }
    spec.cases.push_back(c);
  }
  return std::move(spec);
}

}  // namespace rowsim::app
