#include "config.h"

#include "config_keys.h"
#include "number_text.h"

namespace rowguide {

Config default_config(Mode mode) {
  // The struct's initialisers are the row defaults.
  Config config;
  config.mode = mode;
  if (mode == Mode::kGroove) {
    // The 60 mm wide, 70 mm deep V is 60 * (70 - 20) / 70 = 43 mm wide at
    // 20 mm depth; 15..120 mm accepts a worn or a smeared groove but neither
    // a single rough spot nor a wide hollow.
    config.threshold_mm = 20.0;
    config.min_width_mm = 15.0;
    config.max_width_mm = 120.0;
    // One groove is one V: a gap wider than a third of its 60 mm top is
    // soil between two hollows, not a dropout inside one.
    config.max_gap_mm = 20.0;
  }
  return config;
}

namespace {

std::string range_text(const RealKey& key) {
  return std::string(key.min_exclusive ? "> " : "") + number_text(key.min) + " .. " +
         number_text(key.max) + " " + std::string(key.unit);
}

bool in_range(const RealKey& key, double value) {
  // Written so that NaN is out of range.
  const bool above_min = key.min_exclusive ? value > key.min : value >= key.min;
  return above_min && value <= key.max;
}

}  // namespace

std::vector<std::string> validate(const Config& config) {
  std::vector<std::string> errors;
  for (const RealKey& key : kRealKeys) {
    const double value = config.*key.field;
    if (!in_range(key, value)) {
      errors.push_back(std::string(key.name) + " = " + number_text(value) +
                       " is out of range: allowed " + range_text(key));
    }
  }
  for (const IntegerKey& key : kIntegerKeys) {
    const int value = config.*key.field;
    if (value < key.min || value > key.max) {
      errors.push_back(std::string(key.name) + " = " + std::to_string(value) +
                       " is out of range: allowed an integer " + std::to_string(key.min) + " .. " +
                       std::to_string(key.max));
    }
  }
  if (config.v_min_v > config.v_max_v) {
    errors.push_back("v_min_v = " + number_text(config.v_min_v) + " is larger than v_max_v = " +
                     number_text(config.v_max_v) + ": v_min_v must be <= v_max_v");
  }
  if (config.min_width_mm > config.max_width_mm) {
    errors.push_back("min_width_mm = " + number_text(config.min_width_mm) +
                     " is larger than max_width_mm = " + number_text(config.max_width_mm) +
                     ": min_width_mm must be <= max_width_mm");
  }
  return errors;
}

const char* mode_name(Mode mode) { return mode == Mode::kGroove ? "groove" : "row"; }

const char* lost_target_name(LostTargetPolicy policy) {
  return policy == LostTargetPolicy::kHold ? "hold" : "stop";
}

}  // namespace rowguide
