// The configuration keys: name, field, allowed range, unit and meaning,
// declared once and shared by the parser, the validation and the help text.
#ifndef ROWGUIDE_CONFIG_KEYS_H
#define ROWGUIDE_CONFIG_KEYS_H

#include <array>
#include <string_view>

#include "config.h"

namespace rowguide {

// A key holding a real number, allowed in [min, max] or (min, max].
struct RealKey {
  std::string_view name;
  double Config::*field;
  double min;
  bool min_exclusive;  // true: min itself is not allowed
  double max;
  std::string_view unit;
  std::string_view meaning;
};

// A key holding an integer, allowed in [min, max].
struct IntegerKey {
  std::string_view name;
  int Config::*field;
  int min;
  int max;
  std::string_view meaning;
};

inline constexpr std::string_view kModeKey = "mode";
inline constexpr std::string_view kLostTargetKey = "lost_target";

inline constexpr std::array<RealKey, 10> kRealKeys{{
    {"mount_height_m", &Config::mount_height_m, 0.25, false, 0.75, "m",
     "nominal mirror height above the soil (the laser's measuring range is 0.25-0.75 m)"},
    {"threshold_mm", &Config::threshold_mm, 1.0, false, 100.0, "mm",
     "excess beyond the soil line (above: row, below: groove) that counts as target"},
    {"min_width_mm", &Config::min_width_mm, 0.0, false, 500.0, "mm",
     "narrowest plausible target, measured at the threshold"},
    {"max_width_mm", &Config::max_width_mm, 0.0, true, 750.0, "mm",
     "widest plausible target, measured at the threshold"},
    {"max_gap_mm", &Config::max_gap_mm, 0.0, false, 200.0, "mm",
     "target points closer than this laterally belong to one target"},
    {"window_mm", &Config::window_mm, 0.0, true, 500.0, "mm",
     "largest accepted |target centre| from the sensor centre"},
    {"deadband_mm", &Config::deadband_mm, 0.0, false, 100.0, "mm",
     "no voltage while |moving average| <= this"},
    {"gain_v_per_mm", &Config::gain_v_per_mm, 0.0, true, 1.0, "V/mm",
     "proportional gain: voltage = gain x moving average"},
    {"v_min_v", &Config::v_min_v, 0.0, false, 12.0, "V",
     "smallest voltage magnitude outside the dead band (valve linear range starts)"},
    {"v_max_v", &Config::v_max_v, 0.0, true, 12.0, "V",
     "largest voltage magnitude (valve linear range ends)"},
}};

inline constexpr std::array<IntegerKey, 2> kIntegerKeys{{
    {"min_points", &Config::min_points, 1, 100, "fewest target points in a plausible target"},
    {"moving_average", &Config::moving_average, 1, 9,
     "number of latest detected positions averaged"},
}};

}  // namespace rowguide

#endif  // ROWGUIDE_CONFIG_KEYS_H
