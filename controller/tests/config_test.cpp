// Configuration: defaults, validation messages, the key=value parser and
// the help text.
#include "config.h"

#include <string>

#include "check.h"
#include "config_help.h"
#include "config_keys.h"
#include "config_parser.h"

namespace rowguide {
namespace {

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// The error of parsing `text`, which must fail.
std::string error_of(const char* text) {
  const ParsedConfig parsed = parse_config(text);
  return parsed.config ? std::string("(parsed without error)") : parsed.error;
}

void defaults_are_the_thesis_settings(check::Checker& t) {
  const Config row = default_config(Mode::kRow);
  CHECK(t, row.mode == Mode::kRow);
  CHECK(t, row.mount_height_m == 0.4);
  CHECK(t, row.moving_average == 3);  // N = 3 ...
  CHECK(t, row.deadband_mm == 10.0);  // ... and D = 10 mm: the best setting
  CHECK(t, row.gain_v_per_mm == 0.06);
  CHECK(t, row.v_min_v == 1.0 && row.v_max_v == 8.0);  // valve linear range
  CHECK(t, row.window_mm == 180.0);
  CHECK(t, row.lost_target == LostTargetPolicy::kStop);
  CHECK(t, validate(row).empty());

  const Config groove = default_config(Mode::kGroove);
  CHECK(t, groove.mode == Mode::kGroove);
  CHECK(t, groove.min_width_mm < row.min_width_mm);  // the groove is narrower than a canopy
  CHECK(t, groove.max_width_mm < row.max_width_mm);
  // A canopy's leaves lie up to 40 mm apart under a scan line past the stem,
  // a third of the groove's 60 mm top is soil between two hollows.
  CHECK(t, row.max_gap_mm == 100.0 && groove.max_gap_mm == 20.0);
  CHECK(t, validate(groove).empty());
}

void out_of_range_values_name_key_value_and_range(check::Checker& t) {
  Config config;
  config.mount_height_m = 0.9;
  config.moving_average = 12;
  const auto errors = validate(config);
  CHECK(t, errors.size() == 2);
  CHECK(t, contains(errors.at(0), "mount_height_m = 0.9"));
  CHECK(t, contains(errors.at(0), "0.25 .. 0.75 m"));
  CHECK(t, contains(errors.at(1), "moving_average = 12"));
  CHECK(t, contains(errors.at(1), "1 .. 9"));
}

void every_key_is_range_checked(check::Checker& t) {
  for (const RealKey& key : kRealKeys) {
    Config config;
    config.*key.field = key.max * 2.0 + 1.0;
    const auto errors = validate(config);
    CHECK(t, !errors.empty() && contains(errors.front(), std::string(key.name)));
    config.*key.field = std::nan("");
    CHECK(t, !validate(config).empty());
  }
  for (const IntegerKey& key : kIntegerKeys) {
    Config config;
    config.*key.field = key.min - 1;
    const auto errors = validate(config);
    CHECK(t, errors.size() == 1 && contains(errors.front(), std::string(key.name)));
  }
}

void gain_must_be_positive(check::Checker& t) {
  Config config;
  config.gain_v_per_mm = 0.0;
  const auto errors = validate(config);
  CHECK(t, errors.size() == 1 && contains(errors.front(), "gain_v_per_mm = 0"));
  CHECK(t, contains(errors.front(), "> 0 .. 1 V/mm"));
}

void crossed_limits_are_refused(check::Checker& t) {
  Config config;
  config.v_min_v = 9.0;
  config.min_width_mm = 300.0;
  const auto errors = validate(config);
  CHECK(t, errors.size() == 2);
  CHECK(t, contains(errors.at(0), "v_min_v = 9 is larger than v_max_v = 8"));
  CHECK(t, contains(errors.at(1), "min_width_mm = 300 is larger than max_width_mm = 250"));
}

void empty_text_gives_defaults(check::Checker& t) {
  for (const char* text : {"", "  ", ";", " ; ;\t"}) {
    const ParsedConfig parsed = parse_config(text);
    CHECK(t, parsed.config.has_value() && parsed.error.empty());
    CHECK(t, parsed.config && parsed.config->threshold_mm == Config{}.threshold_mm);
  }
}

void parses_every_kind_of_key(check::Checker& t) {
  const ParsedConfig parsed = parse_config(
      " mode = groove ; mount_height_m=0.45;deadband_mm= 15 ;moving_average=5;"
      "gain_v_per_mm=0.05;v_min_v=0.5;v_max_v=7.5;window_mm=150;threshold_mm=18;"
      "min_width_mm=12;max_width_mm=90;max_gap_mm=25;min_points=4;lost_target=hold;");
  CHECK(t, parsed.error.empty());
  if (!parsed.config) return;
  const Config& c = *parsed.config;
  CHECK(t, c.mode == Mode::kGroove);
  CHECK(t, c.mount_height_m == 0.45);
  CHECK(t, c.deadband_mm == 15.0);
  CHECK(t, c.moving_average == 5);
  CHECK(t, c.gain_v_per_mm == 0.05);
  CHECK(t, c.v_min_v == 0.5 && c.v_max_v == 7.5);
  CHECK(t, c.window_mm == 150.0);
  CHECK(t, c.threshold_mm == 18.0);
  CHECK(t, c.min_width_mm == 12.0 && c.max_width_mm == 90.0);
  CHECK(t, c.max_gap_mm == 25.0);
  CHECK(t, c.min_points == 4);
  CHECK(t, c.lost_target == LostTargetPolicy::kHold);
}

void mode_defaults_apply_whatever_the_key_order(check::Checker& t) {
  // An explicit threshold wins over the mode's default, before or after mode=.
  const ParsedConfig before = parse_config("threshold_mm=30;mode=groove");
  const ParsedConfig after = parse_config("mode=groove;threshold_mm=30");
  CHECK(t, before.config && before.config->threshold_mm == 30.0);
  CHECK(t, after.config && after.config->threshold_mm == 30.0);
  // The mode's other defaults are kept.
  CHECK(t,
        before.config && before.config->max_width_mm == default_config(Mode::kGroove).max_width_mm);
}

void bad_text_is_refused_with_the_key(check::Checker& t) {
  CHECK(t, contains(error_of("speed=3"), "unknown key 'speed'"));
  CHECK(t, contains(error_of("speed=3"), "known keys: mode, mount_height_m"));
  CHECK(t, contains(error_of("mode=ridge"), "mode: expected 'row' or 'groove', got 'ridge'"));
  CHECK(t, contains(error_of("lost_target=coast"), "lost_target: expected 'stop' or 'hold'"));
  CHECK(t, contains(error_of("mount_height_m=high"), "mount_height_m: expected a number in m"));
  CHECK(t, contains(error_of("mount_height_m=0,4"), "got '0,4'"));
  CHECK(t, contains(error_of("mount_height_m="), "mount_height_m: expected a number"));
  CHECK(t, contains(error_of("moving_average=2.5"), "moving_average: expected an integer"));
  CHECK(t, contains(error_of("moving_average=10"), "moving_average = 10 is out of range"));
  CHECK(t, contains(error_of("deadband_mm=-1"), "deadband_mm = -1 is out of range"));
  CHECK(t, contains(error_of("gain_v_per_mm=nan"), "gain_v_per_mm = nan is out of range"));
  CHECK(t, contains(error_of("deadband_mm"), "expected key=value, got 'deadband_mm'"));
  CHECK(t, contains(error_of("=3"), "missing key"));
  CHECK(t, contains(error_of("deadband_mm=5;deadband_mm=6"), "'deadband_mm' is given twice"));
}

void help_lists_every_key_with_defaults(check::Checker& t) {
  const std::string help = config_help_text();
  CHECK(t, contains(help, "mode: row | groove; default row"));
  CHECK(t, contains(help, "lost_target: stop | hold; default stop"));
  for (const RealKey& key : kRealKeys) CHECK(t, contains(help, std::string(key.name) + " ["));
  for (const IntegerKey& key : kIntegerKeys) CHECK(t, contains(help, std::string(key.name) + ":"));
  CHECK(t, contains(help, "mount_height_m [m]: default 0.4; allowed 0.25 .. 0.75"));
  CHECK(t, contains(help, "min_width_mm [mm]: default row 20, groove 15"));
  CHECK(t, contains(help, "moving_average: default 3; allowed an integer 1 .. 9"));
}

}  // namespace
}  // namespace rowguide

int main() {
  using namespace rowguide;
  check::Suite suite;
  suite.run("defaults are the thesis settings", defaults_are_the_thesis_settings);
  suite.run("out-of-range values name key, value and range",
            out_of_range_values_name_key_value_and_range);
  suite.run("every key is range checked", every_key_is_range_checked);
  suite.run("gain must be positive", gain_must_be_positive);
  suite.run("crossed limits are refused", crossed_limits_are_refused);
  suite.run("empty text gives defaults", empty_text_gives_defaults);
  suite.run("parses every kind of key", parses_every_kind_of_key);
  suite.run("mode defaults apply whatever the key order",
            mode_defaults_apply_whatever_the_key_order);
  suite.run("bad text is refused with the key", bad_text_is_refused_with_the_key);
  suite.run("help lists every key with defaults", help_lists_every_key_with_defaults);
  return suite.finish();
}
