// Parses the ABI's configuration string "key=value;key=value" into a Config.
#ifndef ROWGUIDE_CONFIG_PARSER_H
#define ROWGUIDE_CONFIG_PARSER_H

#include <optional>
#include <string>
#include <string_view>

#include "config.h"

namespace rowguide {

// Either a valid configuration or the reason there is none.
struct ParsedConfig {
  std::optional<Config> config;  // set when the text parsed and validated
  std::string error;             // empty when config is set
};

// Whitespace around keys and values is ignored, and so are empty pairs, so
// "" gives the defaults. The mode is applied first, whatever its position,
// so that the mode's defaults (threshold and widths) can be overridden by
// explicit keys. Unknown or repeated keys, malformed numbers and
// out-of-range values are errors that name the key and what is expected.
// Numbers are read locale-independently ("0.4", never "0,4").
ParsedConfig parse_config(std::string_view text);

}  // namespace rowguide

#endif  // ROWGUIDE_CONFIG_PARSER_H
