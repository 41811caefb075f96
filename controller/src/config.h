// Controller parameters: one struct, the thesis's defaults, and validation.
#ifndef ROWGUIDE_CONFIG_H
#define ROWGUIDE_CONFIG_H

#include <string>
#include <vector>

namespace rowguide {

// What the detector looks for in the profile.
enum class Mode {
  kRow,     // crop canopy standing above the soil
  kGroove,  // V-groove line-marker trace cut below the soil
};

// What a face without a plausible target commands.
enum class LostTargetPolicy {
  kStop,  // 0 V: the cylinder stops
  kHold,  // repeat the previous command's voltage
};

// Constant parameters of a controller; the initialisers are the row-mode
// defaults. Lengths keep the thesis's mm where the name says so; ranges and
// meaning of every field are in rowguide.h and in config_keys.h (the single
// table that parsing and validation share).
struct Config {
  Mode mode = Mode::kRow;
  double mount_height_m = 0.4;  // nominal mirror height above soil (m)
  // Soybean plants are about 60 mm tall and 60-250 mm wide; 25 mm above the
  // soil line is three times the RMS of harrowed soil (about 8 mm), so clods
  // are not taken for plants, and still well below the canopy. A scan line often crosses a
  // young plant through one leaflet only (about 30 mm wide), so 20 mm is the
  // narrowest crossing still taken for the row.
  double threshold_mm = 25.0;   // target excess beyond the soil line (mm)
  double min_width_mm = 20.0;   // narrowest plausible target at the threshold (mm)
  double max_width_mm = 250.0;  // widest plausible target at the threshold (mm)
  // The thesis takes one target frame from its left to its right edge. A
  // plant's canopy spans about 100 mm, and a scan line that misses the stem
  // sees its leaves with a gap of 20-40 mm between them (the petioles and
  // stem too thin for a sample to land on): gaps narrower than one canopy
  // lie inside the plant.
  double max_gap_mm = 100.0;    // largest lateral gap bridged inside a target (mm)
  int min_points = 3;           // fewest target points in a plausible target
  double window_mm = 180.0;     // accepted |target centre| from the sensor centre (mm)
  int moving_average = 3;       // number of detected positions averaged
  double deadband_mm = 10.0;    // no voltage while |average| <= this (mm)
  double gain_v_per_mm = 0.06;  // proportional gain (V per mm of average)
  double v_min_v = 1.0;         // smallest voltage magnitude outside the dead band (V)
  double v_max_v = 8.0;         // largest voltage magnitude (V)
  LostTargetPolicy lost_target = LostTargetPolicy::kStop;
};

// The defaults for a mode: the detection keys (threshold and widths) differ
// between a canopy and a groove, the rest is the thesis's best setting
// (N = 3, D = 10 mm, valve linear range 1..8 V).
Config default_config(Mode mode);

// Every problem of the configuration as a readable sentence naming the key,
// its value and the allowed range; empty when the configuration is valid.
std::vector<std::string> validate(const Config& config);

// Text names used by the configuration string.
const char* mode_name(Mode mode);
const char* lost_target_name(LostTargetPolicy policy);

}  // namespace rowguide

#endif  // ROWGUIDE_CONFIG_H
