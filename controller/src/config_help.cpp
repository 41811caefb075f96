#include "config_help.h"

#include "config.h"
#include "config_keys.h"
#include "number_text.h"

namespace rowguide {
namespace {

template <typename Value>
std::string default_text(const Value& row, const Value& groove, const std::string& row_text,
                         const std::string& groove_text) {
  if (row == groove) return row_text;
  return "row " + row_text + ", groove " + groove_text;
}

}  // namespace

std::string config_help_text() {
  const Config row = default_config(Mode::kRow);
  const Config groove = default_config(Mode::kGroove);
  std::string text =
      "rowguide configuration: key=value pairs separated by ';' (empty: all defaults)\n";
  text += "mode: row | groove; default " + std::string(mode_name(row.mode)) +
          "; row: crop canopy above the soil, groove: V-groove line marker below it\n";
  for (const RealKey& key : kRealKeys) {
    text += std::string(key.name) + " [" + std::string(key.unit) + "]: default " +
            default_text(row.*key.field, groove.*key.field, number_text(row.*key.field),
                         number_text(groove.*key.field)) +
            "; allowed " + (key.min_exclusive ? "> " : "") + number_text(key.min) + " .. " +
            number_text(key.max) + "; " + std::string(key.meaning) + "\n";
  }
  for (const IntegerKey& key : kIntegerKeys) {
    text += std::string(key.name) + ": default " +
            default_text(row.*key.field, groove.*key.field, std::to_string(row.*key.field),
                         std::to_string(groove.*key.field)) +
            "; allowed an integer " + std::to_string(key.min) + " .. " + std::to_string(key.max) +
            "; " + std::string(key.meaning) + "\n";
  }
  text += "lost_target: stop | hold; default " + std::string(lost_target_name(row.lost_target)) +
          "; stop: 0 V when no target is found, hold: repeat the last command; "
          "the moving-average history is kept either way\n";
  text += "cross-checks: v_min_v <= v_max_v, min_width_mm <= max_width_mm\n";
  return text;
}

}  // namespace rowguide
