#pragma once
// Scenario files (YAML) in, typed Scenario out. Strict: invalid YAML, an
// empty file, an unknown key, a value of the wrong type or outside its range
// is an InputError naming the file, the line and the key.

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include "sim/scenario/scenario.hpp"

namespace rowsim::scenario {

// The built-in default: soybean rows at 1.0 m/s.
Scenario defaultScenario();

Scenario loadScenario(const std::filesystem::path& file);

// A YAML file's root node; InputError for a missing, empty or invalid file
// (`what` names the kind of file in the message, e.g. "scenario").
YAML::Node readYamlFile(const std::filesystem::path& file, const std::string& what);

// Applies a YAML mapping of scenario keys (nested or dotted) on top of `s`.
// `where` names the source in errors (a file, "--set", a sweep case).
void applyYaml(Scenario& s, const YAML::Node& root, const std::string& where);

// Applies one "dotted.key=value" override (the value is parsed as YAML).
void applyOverride(Scenario& s, const std::string& assignment, const std::string& where);

// Checks that hold between keys (e.g. range_min < range_max); throws InputError.
void validateScenario(const Scenario& s);

// Every key with its value, defaults filled in, plus the expectations.
nlohmann::json scenarioToJson(const Scenario& s);

// docs/scenarios.md's key table, generated from the schema.
std::string keysMarkdown();

}  // namespace rowsim::scenario
