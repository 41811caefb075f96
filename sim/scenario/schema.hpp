#pragma once
// The scenario's keys, declared once: dotted name, unit, allowed range or
// choices, and what it means. Loading, --set overrides, summary.json and
// docs/scenarios.md all go through this table, so a key cannot exist in one
// and be missing from another.

#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "sim/scenario/scenario.hpp"

namespace rowsim::scenario {

// Where a key's value lives inside a Scenario. A run kind (an enum) is one
// of its key's choices, the choice's index being the enum's value.
using ValueRef = std::variant<double*, int*, bool*, std::string*, std::optional<double>*,
                              std::uint64_t*, SimType*, FieldTarget*, RigMotion*, RigTarget*,
                              DriverMode*, field::SoybeanStage*, field::UnevennessClass*>;

struct KeySpec {
  const char* key;   // dotted name, e.g. "sensor.mirror_rpm"
  const char* unit;  // unit of the value as written ("-" if none)
  double min;        // allowed range of a number (inclusive)
  double max;
  std::vector<std::string> choices;  // allowed values of a text key (empty: free text)
  const char* doc;                   // one line: what it is, for docs and errors
  ValueRef (*ref)(Scenario&);        // the value inside a scenario
};

const std::vector<KeySpec>& scenarioKeys();
const KeySpec* findKey(const std::string& key);

}  // namespace rowsim::scenario
