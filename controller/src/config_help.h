// Human-readable table of the configuration keys, for rg_config_help().
#ifndef ROWGUIDE_CONFIG_HELP_H
#define ROWGUIDE_CONFIG_HELP_H

#include <string>

namespace rowguide {

// One line per key: name, unit, default (per mode where they differ),
// allowed range and meaning; generated from config_keys.h and
// default_config(), so it cannot drift from what the parser accepts.
std::string config_help_text();

}  // namespace rowguide

#endif  // ROWGUIDE_CONFIG_HELP_H
