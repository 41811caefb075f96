#include "sim/scenario/load.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <type_traits>

#include "sim/core/input_error.hpp"
#include "sim/scenario/schema.hpp"

namespace rowsim::scenario {
namespace {

// "file:line" of a YAML node, 1-based as editors show it.
std::string at(const std::string& where, const YAML::Node& node) {
  const YAML::Mark mark = node.Mark();
  if (mark.line < 0) return where;
  return where + ":" + std::to_string(mark.line + 1);
}

// What a key accepts, for error messages and docs.
std::string expected(const KeySpec& spec) {
  Scenario probe;  // only to learn the value's type
  std::ostringstream out;
  std::visit(
      [&](auto* value) {
        using T = std::remove_pointer_t<decltype(value)>;
        if constexpr (std::is_same_v<T, bool>) {
          out << "true or false";
        } else if constexpr (std::is_same_v<T, std::string>) {
          if (spec.choices.empty()) {
            out << (std::string(spec.unit) == "path" ? "a file path" : "a text value");
          } else {
            out << "one of";
            for (const auto& c : spec.choices) out << " '" << c << "'";
          }
        } else {
          constexpr bool integral = std::is_same_v<T, int> || std::is_same_v<T, std::uint64_t>;
          out << (integral ? "an integer" : "a number") << " in [" << spec.min << ", "
              << spec.max << "]";
          if (std::string(spec.unit) != "-") out << " " << spec.unit;
          if constexpr (std::is_same_v<T, std::optional<double>>) out << ", or null for the default";
        }
      },
      spec.ref(probe));
  return out.str();
}

[[noreturn]] void fail(const std::string& where, const KeySpec& spec, const std::string& got) {
  throw InputError(where, "key '" + std::string(spec.key) + "': " + got + "; expected " +
                              expected(spec) + " (" + spec.doc + ")");
}

double number(const YAML::Node& node, const std::string& where, const KeySpec& spec) {
  double value = 0;
  if (!node.IsScalar() || !YAML::convert<double>::decode(node, value) || !std::isfinite(value)) {
    fail(where, spec, "'" + (node.IsScalar() ? node.Scalar() : std::string("a non-scalar")) +
                          "' is not a number");
  }
  if (value < spec.min || value > spec.max) {
    std::ostringstream got;
    got << value << " is out of range";
    fail(where, spec, got.str());
  }
  return value;
}

void assign(Scenario& s, const KeySpec& spec, const YAML::Node& node, const std::string& where) {
  std::visit(
      [&](auto* value) {
        using T = std::remove_pointer_t<decltype(value)>;
        if constexpr (std::is_same_v<T, bool>) {
          bool b = false;
          if (!node.IsScalar() || !YAML::convert<bool>::decode(node, b)) {
            fail(where, spec, "'" + (node.IsScalar() ? node.Scalar() : "a non-scalar") + "'");
          }
          *value = b;
        } else if constexpr (std::is_same_v<T, std::string>) {
          if (!node.IsScalar()) fail(where, spec, "a non-scalar value");
          const std::string text = node.Scalar();
          if (!spec.choices.empty() &&
              std::find(spec.choices.begin(), spec.choices.end(), text) == spec.choices.end()) {
            fail(where, spec, "'" + text + "'");
          }
          *value = text;
        } else if constexpr (std::is_same_v<T, std::optional<double>>) {
          if (node.IsNull()) {
            value->reset();
          } else {
            *value = number(node, where, spec);
          }
        } else {
          const double x = number(node, where, spec);
          if constexpr (!std::is_same_v<T, double>) {
            if (x != std::floor(x)) fail(where, spec, "'" + node.Scalar() + "' is not an integer");
          }
          *value = static_cast<T>(x);
          if constexpr (std::is_same_v<T, std::uint64_t>) {
            // Seeds above 2^53 do not survive the trip through a double.
            std::uint64_t exact = 0;
            if (YAML::convert<std::uint64_t>::decode(node, exact)) *value = exact;
          }
        }
      },
      spec.ref(s));
}

void applyExpectations(Scenario& s, const YAML::Node& node, const std::string& where) {
  if (!node.IsMap()) throw InputError(at(where, node), "'expect' must map metric names to {min, max}");
  for (const auto& item : node) {
    const std::string metric = item.first.as<std::string>();
    const YAML::Node& bound = item.second;
    if (!bound.IsMap()) {
      throw InputError(at(where, bound), "expect." + metric + " must be a mapping with min and/or max");
    }
    Expectation e;
    for (const auto& b : bound) {
      const std::string which = b.first.as<std::string>();
      double v = 0;
      if (!b.second.IsScalar() || !YAML::convert<double>::decode(b.second, v)) {
        throw InputError(at(where, b.second), "expect." + metric + "." + which + " must be a number");
      }
      if (which == "min") {
        e.min = v;
      } else if (which == "max") {
        e.max = v;
      } else {
        throw InputError(at(where, b.first),
                         "expect." + metric + ": unknown bound '" + which + "'; expected min or max");
      }
    }
    if (!e.min && !e.max) throw InputError(at(where, bound), "expect." + metric + " has no min or max");
    s.expect[metric] = e;
  }
}

void applyMap(Scenario& s, const YAML::Node& map, const std::string& prefix, const std::string& where) {
  for (const auto& item : map) {
    if (!item.first.IsScalar()) throw InputError(at(where, item.first), "keys must be plain names");
    const std::string key = prefix + item.first.Scalar();
    if (key == "expect") {
      applyExpectations(s, item.second, where);
      continue;
    }
    if (const KeySpec* spec = findKey(key)) {
      assign(s, *spec, item.second, at(where, item.second));
      continue;
    }
    if (item.second.IsMap()) {
      bool is_section = false;
      for (const KeySpec& spec : scenarioKeys()) {
        if (std::string(spec.key).rfind(key + ".", 0) == 0) is_section = true;
      }
      if (is_section) {
        applyMap(s, item.second, key + ".", where);
        continue;
      }
    }
    throw InputError(at(where, item.first),
                     "unknown key '" + key + "' (see docs/scenarios.md or `rowsim keys`)");
  }
}

}  // namespace

std::filesystem::path Scenario::resolve(const std::string& path) const {
  const std::filesystem::path p(path);
  if (p.empty() || p.is_absolute()) return p;
  if (!base_dir.empty() && std::filesystem::exists(base_dir / p)) return base_dir / p;
  return std::filesystem::path(ROWSIM_DATA_DIR) / p;
}

double Scenario::sensorLateralOffset_m() const {
  // Thesis: at the frame centre for the groove (and over the rig's V-model);
  // 300 mm left of it for a crop row, so that with rows 600 mm apart it
  // passes straight over the plants.
  const double default_mm = sim.type == "field" && field.target == "row" ? 300.0 : 0.0;
  return sensor.lateral_offset_mm.value_or(default_mm) * 1e-3;
}

Scenario defaultScenario() {
  Scenario s;
  s.name = "soybean_1.0_default";
  s.description = "Built-in default: soybean rows at 1.0 m/s, 20 m run";
  s.field.target = "row";
  s.tractor.speed_m_s = 1.0;
  return s;
}

void applyYaml(Scenario& s, const YAML::Node& root, const std::string& where) {
  if (!root.IsMap()) {
    throw InputError(where, "expected a mapping of scenario keys at the top level");
  }
  applyMap(s, root, "", where);
}

YAML::Node readYamlFile(const std::filesystem::path& file, const std::string& what) {
  std::ifstream in(file);
  if (!in) throw InputError(file, "cannot open the " + what + " file");
  std::stringstream text;
  text << in.rdbuf();
  if (text.str().find_first_not_of(" \t\r\n") == std::string::npos) {
    throw InputError(file, "the " + what + " file is empty");
  }
  YAML::Node root;
  try {
    root = YAML::Load(text.str());
  } catch (const YAML::Exception& e) {
    throw InputError(file.string() + ":" + std::to_string(e.mark.line + 1),
                     "invalid YAML: " + e.msg);
  }
  if (root.IsNull()) throw InputError(file, "the " + what + " file holds no keys");
  return root;
}

Scenario loadScenario(const std::filesystem::path& file) {
  const YAML::Node root = readYamlFile(file, "scenario");
  Scenario s;
  s.name = file.stem().string();
  s.source = std::filesystem::absolute(file);
  s.base_dir = s.source.parent_path();
  applyYaml(s, root, file.string());
  validateScenario(s);
  return s;
}

void applyOverride(Scenario& s, const std::string& assignment, const std::string& where) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw InputError(where, "'" + assignment + "': expected key=value, e.g. tractor.speed_m_s=1.5");
  }
  const std::string key = assignment.substr(0, eq);
  const std::string text = assignment.substr(eq + 1);
  const KeySpec* spec = findKey(key);
  if (!spec) throw InputError(where, "unknown key '" + key + "' (see `rowsim keys`)");
  YAML::Node value;
  try {
    value = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(where, "key '" + key + "': cannot parse '" + text + "': " + e.msg);
  }
  assign(s, *spec, value, where);
}

void validateScenario(const Scenario& s) {
  const std::string where = s.source.empty() ? std::string("scenario") : s.source.string();
  auto require = [&](bool ok, const std::string& what) {
    if (!ok) throw InputError(where, what);
  };
  require(s.sensor.range_min_mm < s.sensor.range_max_mm,
          "sensor.range_min_mm must be below sensor.range_max_mm");
  require(s.sensor.mount_height_mm > s.sensor.range_min_mm,
          "sensor.mount_height_mm must lie inside the measuring range (above sensor.range_min_mm)");
  require(s.hydraulics.v_min_v < s.hydraulics.v_max_v, "hydraulics.v_min_v must be below v_max_v");
  require(s.hydraulics.rod_mm < s.hydraulics.bore_mm, "hydraulics.rod_mm must be below bore_mm");
  // The terrain is centred on the target line; the tractor's wheels run
  // about 0.7 m either side of the frame centre, which is offset from the
  // sensor by the lateral offset.
  require(std::abs(s.sensorLateralOffset_m()) + 0.7 <= 0.5 * s.field.width_m,
          "field.width_m is too narrow for the tractor's wheels with this sensor.lateral_offset_mm "
          "(needs |offset| + 0.7 m <= width/2)");
  const double needed_m = s.tractor.run_up_m + s.tractor.run_length_m + 4.0;
  require(s.sim.type == "rig" || s.field.length_m >= needed_m,
          "field.length_m must be at least tractor.run_up_m + tractor.run_length_m + 4 m "
          "(the tractor's length and the sensor's lead) = " +
              std::to_string(needed_m) + " m");
  require(s.driver.mode != "replay" || !s.driver.track_csv.empty(),
          "driver.mode 'replay' needs driver.track_csv");
  require(s.rig.motion != "trajectory" || !s.rig.trajectory_csv.empty(),
          "rig.motion 'trajectory' needs rig.trajectory_csv");
  require(s.render.width_px % 2 == 0 && s.render.height_px % 2 == 0,
          "render.width_px and render.height_px must be even (H.264 yuv420p)");
  const auto& metrics = s.sim.type == "rig" ? rigMetricNames(s.rig.motion) : fieldMetricNames();
  for (const auto& [metric, bound] : s.expect) {
    if (std::find(metrics.begin(), metrics.end(), metric) == metrics.end()) {
      std::string known;
      for (const auto& m : metrics) known += " " + m;
      throw InputError(where, "expect: unknown metric '" + metric + "' for this scenario; known:" + known);
    }
    require(!(bound.min && bound.max && *bound.min > *bound.max),
            "expect." + metric + ": min is above max");
  }
}

nlohmann::json scenarioToJson(const Scenario& s) {
  nlohmann::json out = nlohmann::json::object();
  Scenario copy = s;
  for (const KeySpec& spec : scenarioKeys()) {
    nlohmann::json value;
    std::visit(
        [&](auto* v) {
          using T = std::remove_pointer_t<decltype(v)>;
          if constexpr (std::is_same_v<T, std::optional<double>>) {
            value = v->has_value() ? nlohmann::json(**v) : nlohmann::json(nullptr);
          } else {
            value = *v;
          }
        },
        spec.ref(copy));
    out[nlohmann::json::json_pointer("/" + [&] {
      std::string p = spec.key;
      std::replace(p.begin(), p.end(), '.', '/');
      return p;
    }())] = value;
  }
  nlohmann::json expect = nlohmann::json::object();
  for (const auto& [metric, bound] : s.expect) {
    nlohmann::json b = nlohmann::json::object();
    if (bound.min) b["min"] = *bound.min;
    if (bound.max) b["max"] = *bound.max;
    expect[metric] = b;
  }
  out["expect"] = expect;
  return out;
}

std::string keysMarkdown() {
  std::ostringstream md;
  md << "| key | unit | default | accepts | meaning |\n| --- | --- | --- | --- | --- |\n";
  const nlohmann::json defaults = scenarioToJson(Scenario{});
  for (const KeySpec& spec : scenarioKeys()) {
    std::string p = spec.key;
    std::replace(p.begin(), p.end(), '.', '/');
    const nlohmann::json& d = defaults[nlohmann::json::json_pointer("/" + p)];
    std::string shown = d.is_string() ? d.get<std::string>() : d.dump();
    if (shown.empty()) shown = "(empty)";
    md << "| `" << spec.key << "` | " << spec.unit << " | " << shown << " | " << expected(spec)
       << " | " << spec.doc << " |\n";
  }
  return md.str();
}

}  // namespace rowsim::scenario
