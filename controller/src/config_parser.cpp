#include "config_parser.h"

#include <charconv>
#include <system_error>
#include <vector>

#include "config_keys.h"

namespace rowguide {
namespace {

struct Pair {
  std::string_view key;
  std::string_view value;
};

std::string_view trim(std::string_view text) {
  constexpr std::string_view kSpace = " \t\r\n";
  const auto first = text.find_first_not_of(kSpace);
  if (first == std::string_view::npos) return {};
  const auto last = text.find_last_not_of(kSpace);
  return text.substr(first, last - first + 1);
}

std::string quoted(std::string_view text) { return "'" + std::string(text) + "'"; }

// Splits into trimmed pairs; returns an error text for a malformed or
// repeated pair, else an empty string.
std::string split_pairs(std::string_view text, std::vector<Pair>* pairs) {
  while (!text.empty()) {
    const auto end = text.find(';');
    const std::string_view item = trim(text.substr(0, end));
    text = end == std::string_view::npos ? std::string_view{} : text.substr(end + 1);
    if (item.empty()) continue;
    const auto equals = item.find('=');
    if (equals == std::string_view::npos) {
      return "expected key=value, got " + quoted(item);
    }
    const Pair pair{trim(item.substr(0, equals)), trim(item.substr(equals + 1))};
    if (pair.key.empty()) return "missing key before '=' in " + quoted(item);
    for (const Pair& earlier : *pairs) {
      if (earlier.key == pair.key) return "key " + quoted(pair.key) + " is given twice";
    }
    pairs->push_back(pair);
  }
  return {};
}

template <typename Number>
bool read_number(std::string_view text, Number* value) {
  const char* end = text.data() + text.size();
  const auto result = std::from_chars(text.data(), end, *value);
  return result.ec == std::errc() && result.ptr == end;
}

std::string known_keys() {
  std::string keys = std::string(kModeKey);
  for (const RealKey& key : kRealKeys) keys += ", " + std::string(key.name);
  for (const IntegerKey& key : kIntegerKeys) keys += ", " + std::string(key.name);
  return keys + ", " + std::string(kLostTargetKey);
}

// Applies one non-mode pair; returns an error text or an empty string.
std::string apply(const Pair& pair, Config* config) {
  if (pair.key == kLostTargetKey) {
    if (pair.value == "stop") {
      config->lost_target = LostTargetPolicy::kStop;
    } else if (pair.value == "hold") {
      config->lost_target = LostTargetPolicy::kHold;
    } else {
      return "lost_target: expected 'stop' or 'hold', got " + quoted(pair.value);
    }
    return {};
  }
  for (const RealKey& key : kRealKeys) {
    if (pair.key != key.name) continue;
    if (!read_number(pair.value, &(config->*key.field))) {
      return std::string(key.name) + ": expected a number in " + std::string(key.unit) + ", got " +
             quoted(pair.value);
    }
    return {};
  }
  for (const IntegerKey& key : kIntegerKeys) {
    if (pair.key != key.name) continue;
    if (!read_number(pair.value, &(config->*key.field))) {
      return std::string(key.name) + ": expected an integer, got " + quoted(pair.value);
    }
    return {};
  }
  return "unknown key " + quoted(pair.key) + "; known keys: " + known_keys();
}

}  // namespace

ParsedConfig parse_config(std::string_view text) {
  std::vector<Pair> pairs;
  if (std::string error = split_pairs(text, &pairs); !error.empty()) return {{}, error};

  Mode mode = Mode::kRow;
  for (const Pair& pair : pairs) {
    if (pair.key != kModeKey) continue;
    if (pair.value == "row") {
      mode = Mode::kRow;
    } else if (pair.value == "groove") {
      mode = Mode::kGroove;
    } else {
      return {{}, "mode: expected 'row' or 'groove', got " + quoted(pair.value)};
    }
  }

  Config config = default_config(mode);
  for (const Pair& pair : pairs) {
    if (pair.key == kModeKey) continue;
    if (std::string error = apply(pair, &config); !error.empty()) return {{}, error};
  }

  const std::vector<std::string> problems = validate(config);
  if (!problems.empty()) {
    std::string error = problems.front();
    for (std::size_t i = 1; i < problems.size(); ++i) error += "; " + problems[i];
    return {{}, error};
  }
  return {config, {}};
}

}  // namespace rowguide
