#include "sim/app/studies/tune_spec.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>
#include <variant>

#include "sim/app/files/spec_file.hpp"
#include "sim/app/files/yaml_overrides.hpp"
#include "sim/core/input_error.hpp"
#include "sim/metrics/metric_table.hpp"
#include "sim/scenario/load.hpp"
#include "sim/scenario/schema.hpp"

namespace rowsim::app {
namespace {

namespace fs = std::filesystem;

const std::vector<std::string> kMethods = {"sbplx", "bobyqa", "neldermead", "cobyla", "direct"};

std::string numberText(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

double numberOf(const fs::path& file, const YAML::Node& node, const std::string& what) {
  try {
    if (node.IsScalar()) {
      const double v = node.as<double>();
      if (std::isfinite(v)) return v;
    }
  } catch (const YAML::Exception&) {
  }
  throw InputError(at(file, node), what + ": expected a finite number");
}

long wholeNumberOf(const fs::path& file, const YAML::Node& node, const std::string& what, long min,
                   long max) {
  const double v = numberOf(file, node, what);
  if (v != std::floor(v) || v < static_cast<double>(min) || v > static_cast<double>(max)) {
    throw InputError(at(file, node), what + ": expected a whole number from " +
                                         std::to_string(min) + " to " + std::to_string(max));
  }
  return static_cast<long>(v);
}

TuneParameter parameterOf(const fs::path& file, const YAML::Node& key_node,
                          const YAML::Node& value) {
  const std::string& key = keyName(file, key_node);
  const scenario::KeySpec* spec = scenario::findKey(key);
  if (spec == nullptr) {
    throw InputError(at(file, key_node), "unknown scenario key '" + key + "' (see `rowsim keys`)");
  }
  scenario::Scenario probe;
  const scenario::ValueRef ref = spec->ref(probe);
  const bool integer_key = std::holds_alternative<int*>(ref);
  if (!integer_key && !std::holds_alternative<double*>(ref)) {
    throw InputError(at(file, key_node),
                     "parameters." + key + ": only numeric keys can be searched; this one is " +
                         (spec->choices.empty() ? "text or a flag" : "a choice"));
  }
  if (!value.IsMap()) {
    throw InputError(at(file, value.IsNull() ? key_node : value),
                     "parameters." + key + ": expected {kind: integer|real, min: A, max: B}");
  }
  requireUniqueKeys(file, value, "in parameters." + key);
  TuneParameter p;
  p.key = key;
  bool has_kind = false, has_min = false, has_max = false;
  for (const auto& item : value) {
    const std::string& field = keyName(file, item.first);
    if (field == "kind") {
      const std::string kind = item.second.IsScalar() ? item.second.Scalar() : "";
      if (kind != "integer" && kind != "real") {
        throw InputError(at(file, item.second),
                         "parameters." + key + ".kind: expected integer or real");
      }
      p.integer = kind == "integer";
      has_kind = true;
    } else if (field == "min") {
      p.min = numberOf(file, item.second, "parameters." + key + ".min");
      has_min = true;
    } else if (field == "max") {
      p.max = numberOf(file, item.second, "parameters." + key + ".max");
      has_max = true;
    } else {
      throw InputError(at(file, item.first), "parameters." + key + ": unknown key '" + field +
                                                 "'; expected kind, min and max");
    }
  }
  if (!has_kind || !has_min || !has_max) {
    throw InputError(at(file, key_node), "parameters." + key + ": needs kind, min and max");
  }
  if (integer_key && !p.integer) {
    throw InputError(at(file, key_node),
                     "parameters." + key + ": the key takes whole numbers: kind: integer");
  }
  if (!(p.min < p.max)) {
    throw InputError(at(file, key_node), "parameters." + key + ": min must be below max");
  }
  if (p.min < spec->min || p.max > spec->max) {
    throw InputError(at(file, key_node),
                     "parameters." + key + ": the range must lie within the key's own, " +
                         numberText(spec->min) + " to " + numberText(spec->max) + " " + spec->unit);
  }
  if (p.integer && (p.min != std::floor(p.min) || p.max != std::floor(p.max))) {
    throw InputError(
        at(file, key_node),
        "parameters." + key + ": an integer parameter's min and max are whole numbers");
  }
  return p;
}

// What a tune file's keys fill in as it is read.
struct TuneReading {
  TuneSpec spec;
  Settings common;
};

std::vector<SpecFileKey> tuneFileKeys(const fs::path& file, TuneReading& r) {
  TuneSpec& spec = r.spec;
  return {
      nameKey(file, "the tune", "it", spec.name),
      descriptionKey(file),
      {"scenarios",
       {"scenario"},
       "a scenario file or a list of them, relative to this file",
       "what each candidate runs, every scenario once a seed",
       "what to tune on",
       [&file, &spec](const YAML::Node& key, const YAML::Node& v) {
         const std::string name = key.Scalar();
         const YAML::Node list = v.IsSequence() ? v : YAML::Node();
         if (v.IsScalar()) {
           spec.scenarios.push_back(spec.source.parent_path() / textOf(file, key, v));
         } else if (list && list.size() > 0) {
           for (const auto& s : list) {
             spec.scenarios.push_back(spec.source.parent_path() / textOf(file, key, s));
           }
         } else {
           throw InputError(at(file, v.IsNull() ? key : v),
                            name + ": expected a scenario file or a list of them");
         }
       }},
      setKey(file, "overrides for every run", r.common),
      {"parameters",
       {},
       "`key: {kind: integer or real, min: A, max: B}` of numeric scenario keys",
       "what the search varies, within each key's own range",
       "what to search",
       [&file, &spec](const YAML::Node& key, const YAML::Node& v) {
         if (!v.IsMap() || v.size() == 0) {
           throw InputError(at(file, v.IsNull() ? key : v),
                            "parameters: expected key: {kind, min, max} for each searched key");
         }
         requireUniqueKeys(file, v, "in 'parameters'");
         for (const auto& p : v) spec.parameters.push_back(parameterOf(file, p.first, p.second));
       }},
      {"objective",
       {},
       "`metric: weight`",
       "what to minimise: the weighted sum of run metrics",
       "what to minimise",
       [&file, &spec](const YAML::Node& key, const YAML::Node& v) {
         if (!v.IsMap() || v.size() == 0) {
           throw InputError(at(file, v.IsNull() ? key : v),
                            "objective: expected metric: weight for each term");
         }
         requireUniqueKeys(file, v, "in 'objective'");
         for (const auto& t : v) {
           spec.objective.push_back(
               {keyName(file, t.first), numberOf(file, t.second, "objective." + t.first.Scalar())});
         }
       }},
      {"constraints",
       {},
       "`metric: {min: A, max: B}`",
       "bounds on a metric's mean over the seeds, per scenario; a candidate that breaks one gets "
       "the penalty",
       "",
       [&file, &spec](const YAML::Node&, const YAML::Node& v) {
         if (!v.IsMap()) throw InputError(at(file, v), "constraints: expected metric: {min, max}");
         requireUniqueKeys(file, v, "in 'constraints'");
         for (const auto& c : v) {
           TuneConstraint constraint{keyName(file, c.first), std::nullopt, std::nullopt};
           if (!c.second.IsMap() || c.second.size() == 0) {
             throw InputError(at(file, c.first), "constraints." + constraint.metric +
                                                     ": expected {min: A} and/or {max: B}");
           }
           for (const auto& bound : c.second) {
             const std::string& which = keyName(file, bound.first);
             const std::string what = "constraints." + constraint.metric + "." + which;
             if (which == "min") {
               constraint.min = numberOf(file, bound.second, what);
             } else if (which == "max") {
               constraint.max = numberOf(file, bound.second, what);
             } else {
               throw InputError(at(file, bound.first), what + ": unknown; expected min or max");
             }
           }
           spec.constraints.push_back(constraint);
         }
       }},
      {"seeds",
       {},
       "a whole number, 1 to 100",
       "seeds 1..K each candidate runs, the same for every candidate (default 3)",
       "",
       [&file, &spec](const YAML::Node&, const YAML::Node& v) {
         spec.seeds = static_cast<int>(wholeNumberOf(file, v, "seeds", 1, 100));
       }},
      {"holdout_seeds",
       {},
       "a whole number, 1 to 100",
       "fresh seeds K+1..K+H the best candidate and the base are run on after the search (default "
       "5)",
       "",
       [&file, &spec](const YAML::Node&, const YAML::Node& v) {
         spec.holdout_seeds = static_cast<int>(wholeNumberOf(file, v, "holdout_seeds", 1, 100));
       }},
      {"budget",
       {},
       "a whole number of runs, 1 to 1000000",
       "the runs the search may spend",
       "how many runs the search may spend",
       [&file, &spec](const YAML::Node&, const YAML::Node& v) {
         spec.budget_runs = static_cast<std::size_t>(wholeNumberOf(file, v, "budget", 1, 1000000));
       }},
      {"method",
       {},
       "sbplx, bobyqa, neldermead, cobyla or direct",
       "NLopt's algorithm for the real keys (default sbplx)",
       "",
       [&file, &spec](const YAML::Node& key, const YAML::Node& v) {
         spec.method = textOf(file, key, v);
         if (std::find(kMethods.begin(), kMethods.end(), spec.method) == kMethods.end()) {
           throw InputError(at(file, v),
                            "method: '" + spec.method +
                                "' is not one of sbplx, bobyqa, neldermead, cobyla, direct");
         }
       }},
      {"penalty",
       {},
       "a number >= 0",
       "added to the objective per unit of a constraint's relative violation (default 100)",
       "",
       [&file, &spec](const YAML::Node&, const YAML::Node& v) {
         spec.penalty = numberOf(file, v, "penalty");
         if (spec.penalty < 0) throw InputError(at(file, v), "penalty: expected a number >= 0");
       }},
  };
}

}  // namespace

std::string tuneFileKeysMarkdown() {
  TuneReading unused;
  return specFileKeysMarkdown(tuneFileKeys({}, unused));
}

TuneSpec loadTune(const fs::path& file) {
  const YAML::Node root = scenario::readYamlFile(file, "tune");
  TuneReading r;
  r.spec.source = fs::absolute(file);
  r.spec.name = file.stem().string();
  readSpecFile(file, root, tuneFileKeys(file, r),
               "a mapping with scenarios, parameters, objective and budget");
  TuneSpec& spec = r.spec;
  const Settings& common = r.common;
  for (const Setting& s : common) {
    for (const TuneParameter& p : spec.parameters) {
      if (s.key == p.key) {
        throw InputError(s.key_at, "key '" + s.key + "' is in both 'set' and 'parameters'");
      }
    }
    if (s.key == "sim.seed") {
      throw InputError(s.key_at, "sim.seed is the tune's own (seeds, holdout_seeds)");
    }
    spec.sets.emplace_back(s.key, s.text);
  }

  // Each scenario with the common overrides, and the metrics it reports.
  for (const fs::path& scenario_file : spec.scenarios) {
    scenario::Scenario s = scenario::loadScenario(scenario_file);
    for (const Setting& c : common) {
      scenario::applyValue(s, c.key, c.value, c.value.IsNull() ? c.key_at : at(file, c.value));
    }
    scenario::validateScenario(s);
    const std::vector<std::string> metrics = metrics::producedMetricNames(s.runKind());
    std::vector<std::string> used;
    for (const TuneTerm& t : spec.objective) used.push_back(t.metric);
    for (const TuneConstraint& c : spec.constraints) used.push_back(c.metric);
    for (const std::string& m : used) {
      if (std::find(metrics.begin(), metrics.end(), m) == metrics.end()) {
        throw InputError(file, "metric '" + m + "' is not one that " +
                                   scenario_file.filename().string() +
                                   " reports (see `rowsim metrics`)");
      }
    }
  }
  // The base, then at least one candidate for each combination of the
  // integer parameters' values.
  std::size_t combinations = 1;
  for (const TuneParameter& p : spec.parameters) {
    if (p.integer) combinations *= static_cast<std::size_t>(p.max - p.min + 1);
  }
  if ((combinations + 1) * spec.runsPerCandidate() > spec.budget_runs) {
    throw InputError(file, "budget: " + std::to_string(spec.budget_runs) +
                               " runs do not reach the base and one candidate for each of the " +
                               std::to_string(combinations) +
                               " combinations of the integer parameters (" +
                               std::to_string(spec.runsPerCandidate()) +
                               " runs each: scenarios x seeds); give at least " +
                               std::to_string((combinations + 1) * spec.runsPerCandidate()));
  }
  std::set<std::string> stems;
  for (const fs::path& s : spec.scenarios) {
    if (!stems.insert(s.stem().string()).second) {
      throw InputError(
          file, "two scenarios named " + s.stem().string() + ": their results would share a name");
    }
  }
  return std::move(spec);
}

}  // namespace rowsim::app
