#pragma once
// Scenario files (YAML) in, typed Scenario out. Strict: invalid YAML, an
// empty file, a second YAML document, a key given twice, an unknown key, a
// value of the wrong type or outside its range is an InputError naming the
// file, the line and the key.

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "sim/scenario/scenario.hpp"

namespace rowsim::scenario {

// The built-in default: soybean rows at 1.0 m/s.
Scenario defaultScenario();

// `origin`: the file `file` is a copy of (a sweep's snapshot of its base):
// the scenario is named after it, its relative paths resolve from its
// folder and the summary names it. Empty: `file` itself. A file this
// process read before, holding the same text, is not parsed again: its
// scenario is copied, and validated again.
Scenario loadScenario(const std::filesystem::path& file, const std::filesystem::path& origin = {});

// A YAML file's root node; InputError for a missing, unreadable, empty or
// invalid file and for one holding more than one YAML document (`what` names
// the kind of file in the message, e.g. "scenario").
YAML::Node readYamlFile(const std::filesystem::path& file, const std::string& what);

// Applies a YAML mapping of scenario keys (nested or dotted) on top of `s`;
// each key may be given once. `where` names the source in errors (a file).
void applyYaml(Scenario& s, const YAML::Node& root, const std::string& where);

// Applies one key's value as a YAML node ("file:line" in `where`).
void applyValue(Scenario& s, const std::string& key, const YAML::Node& value,
                const std::string& where);

// Applies one "dotted.key=value" override. A text key takes the value exactly
// as written and sim.seed follows parseSeed; other values are read as YAML
// (a number, true/false, null).
void applyOverride(Scenario& s, const std::string& assignment, const std::string& where);

// Why `text` cannot be a text value (not UTF-8, or holding a NUL: it goes
// into summary.json); empty if it can.
std::string textProblem(const std::string& text);

// Why `name` cannot name a scenario or sweep (it names the output folder);
// empty if it can.
std::string nameProblem(const std::string& name);

// Checks that hold between keys (e.g. range_min < range_max); throws InputError.
void validateScenario(const Scenario& s);

// Every key with its value, defaults filled in, plus the expectations.
nlohmann::json scenarioToJson(const Scenario& s);

// docs/scenarios.md's key table, generated from the schema.
std::string keysMarkdown();

}  // namespace rowsim::scenario
