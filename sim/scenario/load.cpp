#include "sim/scenario/load.hpp"

#include <yaml-cpp/eventhandler.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iomanip>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <sstream>
#include <type_traits>
#include <vector>

#include "sim/core/input_error.hpp"
#include "sim/core/units.hpp"
#include "sim/field/cubic_spline.hpp"
#include "sim/field/elevation_raster.hpp"
#include "sim/input/csv_table.hpp"
#include "sim/input/input_file.hpp"
#include "sim/input/name_list.hpp"
#include "sim/input/seed_text.hpp"
#include "sim/metrics/metric_table.hpp"
#include "sim/scenario/schema.hpp"

namespace rowsim::scenario {
namespace {

// The tractor's wheels run about this far either side of its centre [m].
constexpr double kWheelHalfTrack_m = 0.7;
constexpr std::size_t kMaxNameLength = 100;

// "file:line" of a YAML node, 1-based as editors show it.
std::string at(const std::string& where, const YAML::Node& node) {
  const YAML::Mark mark = node.Mark();
  if (mark.line < 0) return where;
  return where + ":" + std::to_string(mark.line + 1);
}

// What a node that is not one value holds, for messages.
std::string shapeOf(const YAML::Node& node) {
  return node.IsSequence() ? "a list" : node.IsMap() ? "a mapping" : "'" + node.Scalar() + "'";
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
        } else if constexpr (std::is_same_v<T, std::string> || std::is_enum_v<T>) {
          if (spec.choices.empty()) {
            out << (std::string(spec.unit) == "path" ? "a file path" : "a text value");
          } else {
            out << "one of";
            for (const auto& c : spec.choices) out << " '" << c << "'";
          }
        } else if constexpr (std::is_same_v<T, std::uint64_t>) {
          out << kSeedRule;  // the only 64-bit key is sim.seed
        } else {
          out << (std::is_same_v<T, int> ? "an integer" : "a number") << " in [" << spec.min << ", "
              << spec.max << "]";
          if (std::string(spec.unit) != "-") out << " " << spec.unit;
          if constexpr (std::is_same_v<T, std::optional<double>>)
            out << ", or null for the default";
        }
      },
      spec.ref(probe));
  return out.str();
}

[[noreturn]] void fail(const std::string& where, const KeySpec& spec, const std::string& got) {
  throw InputError(where, "key '" + std::string(spec.key) + "': " + got + "; expected " +
                              expected(spec) + " (" + spec.doc + ")");
}

// The one value a key needs, as written.
const std::string& scalarOf(const YAML::Node& node, const std::string& where, const KeySpec& spec) {
  if (node.IsNull()) fail(where, spec, "no value given");
  if (!node.IsScalar()) fail(where, spec, shapeOf(node) + " where one value belongs");
  return node.Scalar();
}

// A number or a truth value is written plainly: a quoted scalar ("60") or
// one tagged !!str is text, as YAML itself reads it, whatever it spells.
const std::string& plainScalarOf(const YAML::Node& node, const std::string& where,
                                 const KeySpec& spec) {
  const std::string& text = scalarOf(node, where, spec);
  if (node.Tag() != "?") {
    fail(where, spec, "'" + text + "' is written as text (quoted, or tagged " + node.Tag() + ")");
  }
  return text;
}

// `value` with as many digits as it takes to tell it from its neighbours
// (1.0000000000000002 is not 1).
std::string exactText(double value) {
  for (int digits = 6; digits <= 17; ++digits) {
    std::ostringstream out;
    out << std::setprecision(digits) << value;
    // strtod, not stod: a subnormal value reads back (with ERANGE) instead of throwing.
    if (std::strtod(out.str().c_str(), nullptr) == value) return out.str();
  }
  std::ostringstream out;
  out << std::setprecision(17) << value;
  return out.str();
}

double number(const YAML::Node& node, const std::string& where, const KeySpec& spec) {
  const std::string& text = plainScalarOf(node, where, spec);
  double value = 0;
  if (!YAML::convert<double>::decode(node, value) || !std::isfinite(value)) {
    fail(where, spec, "'" + text + "' is not a number");
  }
  if (value < spec.min || value > spec.max)
    fail(where, spec, exactText(value) + " is out of range");
  return value;
}

// The text keys that hold a list, and what separates its items when the
// list is written as one text ("front_left_wheel, front_right_wheel, …");
// a scenario file may write them as a YAML sequence instead.
const char* listSeparator(const std::string& key) {
  if (key == "tractor.wheel_links" || key == "tractor.steered_wheels" ||
      key == "tractor.hitch_xyz_m") {
    return ",";
  }
  if (key == "models.package_path") return ":";
  return nullptr;
}

// A YAML sequence of plain items given to a list-valued text key, as the
// text the key reads.
std::string joinedList(const YAML::Node& node, const std::string& where, const KeySpec& spec,
                       const std::string& separator) {
  if (node.size() == 0) fail(where, spec, "an empty list");
  std::string joined;
  for (const YAML::Node& item : node) {
    if (!item.IsScalar()) fail(where, spec, "a list holding " + shapeOf(item));
    const std::string& text = item.Scalar();
    if (text.empty() || text.find(separator) != std::string::npos) {
      fail(where, spec, "a list item '" + text + "' (empty, or holding '" + separator + "')");
    }
    joined += (joined.empty() ? "" : separator) + text;
  }
  return joined;
}

void assign(Scenario& s, const KeySpec& spec, const YAML::Node& node, const std::string& where) {
  std::visit(
      [&](auto* value) {
        using T = std::remove_pointer_t<decltype(value)>;
        if constexpr (std::is_same_v<T, std::optional<double>>) {
          if (node.IsNull()) {
            value->reset();
          } else {
            *value = number(node, where, spec);
          }
        } else if constexpr (std::is_same_v<T, bool>) {
          bool b = false;
          const std::string& text = plainScalarOf(node, where, spec);
          if (!YAML::convert<bool>::decode(node, b)) fail(where, spec, "'" + text + "'");
          *value = b;
        } else if constexpr (std::is_same_v<T, std::string> || std::is_enum_v<T>) {
          const char* separator = listSeparator(spec.key);
          const std::string text = separator != nullptr && node.IsSequence()
                                       ? joinedList(node, where, spec, separator)
                                       : scalarOf(node, where, spec);
          const std::string problem = textProblem(text);
          if (!problem.empty()) fail(where, spec, "the text " + problem);
          if (std::string(spec.key) == "name") {
            const std::string bad_name = nameProblem(text);
            if (!bad_name.empty()) {
              throw InputError(where,
                               "key 'name': '" + text + "' cannot name the scenario: " + bad_name);
            }
          }
          const auto choice = std::find(spec.choices.begin(), spec.choices.end(), text);
          if (!spec.choices.empty() && choice == spec.choices.end()) {
            fail(where, spec, "'" + text + "'");
          }
          if constexpr (std::is_enum_v<T>) {
            *value = static_cast<T>(choice - spec.choices.begin());
          } else {
            *value = text;
          }
        } else if constexpr (std::is_same_v<T, std::uint64_t>) {
          *value = parseSeed(scalarOf(node, where, spec), where + ": key '" + spec.key + "'");
        } else {
          const double x = number(node, where, spec);
          if constexpr (std::is_same_v<T, int>) {
            if (x != std::floor(x)) fail(where, spec, "'" + node.Scalar() + "' is not an integer");
          }
          *value = static_cast<T>(x);
        }
      },
      spec.ref(s));
}

// Every key met in one file by its full dotted name, with its line: a key
// given twice (also once nested and once dotted) is an error, where yaml-cpp
// would let the last one win.
using SeenKeys = std::map<std::string, int>;

void noteKey(SeenKeys& seen, const std::string& key, const YAML::Node& key_node,
             const std::string& where) {
  const auto [first, is_new] = seen.emplace(key, key_node.Mark().line + 1);
  if (!is_new) {
    throw InputError(at(where, key_node), "key '" + key + "' is given twice (first at line " +
                                              std::to_string(first->second) +
                                              "); give each key once");
  }
}

const std::string& keyName(const YAML::Node& key_node, const std::string& where) {
  if (!key_node.IsScalar()) throw InputError(at(where, key_node), "keys must be plain names");
  return key_node.Scalar();
}

void applyExpectations(Scenario& s, const YAML::Node& node, const std::string& node_at,
                       const std::string& where, SeenKeys& seen) {
  if (!node.IsMap()) {
    throw InputError(node_at,
                     "'expect' must map metric names to {min, max} (e.g. expect: "
                     "{tractor_rms_mm: {max: 60}})");
  }
  for (const auto& item : node) {
    const std::string metric = keyName(item.first, where);
    noteKey(seen, "expect." + metric, item.first, where);
    const YAML::Node& bound = item.second;
    if (!bound.IsMap()) {
      throw InputError(at(where, bound.IsNull() ? item.first : bound),
                       "expect." + metric + " must be a mapping with min and/or max");
    }
    Expectation e;
    for (const auto& b : bound) {
      const std::string which = keyName(b.first, where);
      const std::string name = "expect." + metric + "." + which;
      noteKey(seen, name, b.first, where);
      if (which != "min" && which != "max") {
        throw InputError(at(where, b.first), "expect." + metric + ": unknown bound '" + which +
                                                 "'; expected min or max");
      }
      double v = 0;
      if (!b.second.IsScalar() || !YAML::convert<double>::decode(b.second, v)) {
        throw InputError(at(where, b.second.IsNull() ? b.first : b.second),
                         name + " must be a number");
      }
      // yaml-cpp reads .nan and .inf as numbers: a NaN bound would always hold.
      if (!std::isfinite(v)) {
        throw InputError(at(where, b.second),
                         name + " must be a finite number (got '" + b.second.Scalar() + "')");
      }
      (which == "min" ? e.min : e.max) = v;
    }
    if (!e.min && !e.max)
      throw InputError(at(where, bound), "expect." + metric + " has no min or max");
    s.expect[metric] = e;
  }
}

bool isSection(const std::string& key) {
  for (const KeySpec& spec : scenarioKeys()) {
    if (std::string(spec.key).rfind(key + ".", 0) == 0) return true;
  }
  return false;
}

// "sim: {seed: 1}": the section's first key that is not text, with its default.
std::string sectionExample(const std::string& section) {
  const nlohmann::json defaults = scenarioToJson(Scenario{});
  for (const KeySpec& spec : scenarioKeys()) {
    const std::string key = spec.key;
    if (key.rfind(section + ".", 0) != 0) continue;
    const std::string leaf = key.substr(section.size() + 1);
    const nlohmann::json& value = defaults.at(section).at(leaf);
    if (!value.is_string()) return section + ": {" + leaf + ": " + value.dump() + "}";
  }
  return section + ": {...}";
}

void applyMap(Scenario& s, const YAML::Node& map, const std::string& prefix,
              const std::string& where, SeenKeys& seen) {
  for (const auto& item : map) {
    const std::string key = prefix + keyName(item.first, where);
    noteKey(seen, key, item.first, where);
    // A null value has the mark of what follows it: name the key's line.
    const std::string value_at = at(where, item.second.IsNull() ? item.first : item.second);
    if (key == "expect") {
      applyExpectations(s, item.second, value_at, where, seen);
      continue;
    }
    if (const KeySpec* spec = findKey(key)) {
      assign(s, *spec, item.second, value_at);
      continue;
    }
    if (isSection(key)) {
      if (!item.second.IsMap()) {
        throw InputError(value_at, "'" + key +
                                       "' is a section: expected a mapping of its keys (e.g. " +
                                       sectionExample(key) + ")");
      }
      applyMap(s, item.second, key + ".", where, seen);
      continue;
    }
    throw InputError(at(where, item.first),
                     "unknown key '" + key + "' (see docs/scenarios.md or `rowsim keys`)");
  }
}

// Offset of the first byte that breaks UTF-8 (RFC 3629: no overlong forms,
// no surrogates, nothing above U+10FFFF), or npos.
std::size_t firstInvalidUtf8(const std::string& text) {
  std::size_t i = 0;
  while (i < text.size()) {
    const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
    const unsigned char lead = byte(i);
    if (lead < 0x80) {
      ++i;
      continue;
    }
    std::size_t length = 0;
    unsigned char second_min = 0x80, second_max = 0xBF;
    if (lead >= 0xC2 && lead <= 0xDF) {
      length = 2;
    } else if (lead >= 0xE0 && lead <= 0xEF) {
      length = 3;
      if (lead == 0xE0) second_min = 0xA0;  // overlong
      if (lead == 0xED) second_max = 0x9F;  // surrogates
    } else if (lead >= 0xF0 && lead <= 0xF4) {
      length = 4;
      if (lead == 0xF0) second_min = 0x90;  // overlong
      if (lead == 0xF4) second_max = 0x8F;  // above U+10FFFF
    } else {
      return i;
    }
    if (i + length > text.size() || byte(i + 1) < second_min || byte(i + 1) > second_max) return i;
    for (std::size_t k = 2; k < length; ++k) {
      if ((byte(i + k) & 0xC0) != 0x80) return i;
    }
    i += length;
  }
  return std::string::npos;
}

std::string hexByte(char c) {
  char text[8];
  std::snprintf(text, sizeof text, "0x%02x", static_cast<unsigned char>(c));
  return text;
}

// The role keys name links plainly: four distinct wheels, steered ones
// among them, a hitch link or a hitch point of three numbers.
void checkTractorRoles(const Scenario& s, const std::string& where) {
  const TractorParams& t = s.tractor;
  if (t.chassis_link.empty()) throw InputError(where, "tractor.chassis_link must name a link");
  const std::vector<std::string> wheels = splitList(t.wheel_links);
  std::set<std::string> distinct(wheels.begin(), wheels.end());
  if (wheels.size() != 4 || distinct.size() != 4 || distinct.count("") > 0) {
    throw InputError(where, "tractor.wheel_links is '" + t.wheel_links +
                                "'; expected four distinct link names, front-left, front-right, "
                                "rear-left, rear-right, ',' between");
  }
  for (const std::string& steered : splitList(t.steered_wheels)) {
    if (distinct.count(steered) == 0) {
      throw InputError(where, "tractor.steered_wheels names '" + steered +
                                  "', which is not one of tractor.wheel_links (" + t.wheel_links +
                                  ")");
    }
  }
  double xyz[3];
  if (!t.hitch_xyz_m.empty() && !parseTriple(t.hitch_xyz_m, xyz)) {
    throw InputError(where, "tractor.hitch_xyz_m is '" + t.hitch_xyz_m +
                                "'; expected three numbers 'x, y, z' in metres");
  }
  if (t.hitch_xyz_m.empty() && t.hitch_link.empty()) {
    throw InputError(where,
                     "tractor.hitch_link must name a link, or tractor.hitch_xyz_m give "
                     "the hitch point");
  }
}

// The tractor's centre runs `lateral_m` to the left of `from` less the
// sensor's lateral offset; its wheels must stay on the terrain, which is
// centred on y = 0. `row` names the file's row for the message.
void requireWheelsOnField(const Scenario& s, const std::filesystem::path& file,
                          const std::string& row, double lateral_m, const std::string& from) {
  const double limit_m = 0.5 * s.field.width_m - kWheelHalfTrack_m;
  const double centre_m = lateral_m - s.sensorLateralOffset_m();
  if (std::abs(centre_m) <= limit_m) return;
  std::ostringstream problem;
  problem << row << " puts the tractor's wheels off the field: its centre would be " << centre_m
          << " m from " << from
          << " (sensor.lateral_offset_mm included), at most field.width_m / 2 - "
          << kWheelHalfTrack_m << " m = " << limit_m << " m";
  throw InputError(file, problem.str());
}

// The replayed track must keep the wheels on the generated terrain and cover
// the measured run: beyond its ends the table holds its end values.
void checkReplayTrack(const Scenario& s) {
  const std::filesystem::path file = s.resolve(s.driver.track_csv);
  const InterpolationTable track = readInterpolationTable(file, "distance_m, lateral_offset_m");
  std::ostringstream problem;
  if (track.x.front() > 0.0 || track.x.back() < s.tractor.run_length_m) {
    problem << "driver.track_csv: distance_m runs from " << track.x.front() << " to "
            << track.x.back() << " m, but the measured run is 0 to " << s.tractor.run_length_m
            << " m (tractor.run_length_m); the track must cover it";
    throw InputError(file, problem.str());
  }
  for (std::size_t i = 0; i < track.x.size(); ++i) {
    std::ostringstream row;
    row << "driver.track_csv: lateral_offset_m " << track.y[i] << " at distance_m " << track.x[i];
    requireWheelsOnField(s, file, row.str(), track.y[i], "the target line");
  }
}

// Surveyed plants must stand on the field, with a physical height and width.
void checkSurveyedPlants(const Scenario& s) {
  const std::filesystem::path file = s.resolve(s.field.plants_csv);
  if (s.field.target != FieldTarget::kRow) {
    throw InputError(file, "field.plants_csv: surveyed plants need field.target 'row'");
  }
  const NamedColumns plants = readNamedColumns(file, "surveyed plants", kSurveyedPlantColumns,
                                               kSurveyedPlantOptionalColumns);
  std::size_t on_field = 0;
  for (std::size_t i = 0; i < plants.rows(); ++i) {
    const std::string where = file.string() + ":" + std::to_string(plants.lines[i]);
    const double x_m = plants.columns.at("x_m")[i];
    const double y_m = plants.columns.at("y_m")[i];
    // A survey may cover more of the row than the field simulates: plants
    // beyond its ends are left out. Across, the terrain is the field.
    if (std::abs(y_m) > 0.5 * s.field.width_m) {
      std::ostringstream problem;
      problem << "field.plants_csv: the plant at x_m " << x_m << ", y_m " << y_m
              << " is off the field's width (|y| up to " << 0.5 * s.field.width_m
              << " m, field.width_m / 2; the field is centred on y = 0)";
      throw InputError(where, problem.str());
    }
    on_field += x_m >= 0.0 && x_m <= s.field.length_m ? 1 : 0;
    for (const char* column : {"height_mm", "leaf_width_mm"}) {
      if (!plants.has(column)) continue;
      const double value_mm = plants.columns.at(column)[i];
      if (!(value_mm > 0.0 && value_mm <= 1000.0)) {
        throw InputError(where, std::string("field.plants_csv: ") + column + " " +
                                    std::to_string(value_mm) +
                                    " is outside (0, 1000] mm (a young soybean plant is 30-200)");
      }
    }
    if (plants.has("trifoliates")) {
      const double count = plants.columns.at("trifoliates")[i];
      if (!(count >= 0.0 && count <= field::kMaxUnfoldedTrifoliates &&
            count == std::floor(count))) {
        std::ostringstream problem;
        problem << "field.plants_csv: trifoliates " << count << " is not a whole number in [0, "
                << field::kMaxUnfoldedTrifoliates
                << "] (unfolded trifoliate leaves on the main stem: 0 at VC, n at Vn)";
        throw InputError(where, problem.str());
      }
    }
  }
  if (on_field == 0) {
    throw InputError(file, "field.plants_csv: no plant lies on the field (x 0 to " +
                               std::to_string(s.field.length_m) + " m, field.length_m)");
  }
}

// A row runs along the field: at most this slope from its x axis [-] (27 deg).
constexpr double kMaxRowSlope = 0.5;
// A compact tractor turns no tighter than this [m] (a 30-35 PS class's
// turning radius is 2.5-3 m).
constexpr double kMinRowTurningRadius_m = 2.5;
// The curve between surveyed points is checked this often along x [m].
constexpr double kCurveCheckStep_m = 0.05;

// The spline through the surveyed points, checked between them as well:
// two points 1 cm apart can swing it metres off the field. Along the field
// it must keep the wheels on the terrain, run within kMaxRowSlope of x and
// bend no tighter than kMinRowTurningRadius_m. Names the points around the
// first place it does not.
void checkSurveyedCurve(const Scenario& s, const std::filesystem::path& file,
                        const InterpolationTable& line) {
  const field::CubicSpline spline(line.x, line.y);
  for (std::size_t i = 0; i + 1 < line.x.size(); ++i) {
    const double from_m = std::max(line.x[i], 0.0);
    const double to_m = std::min(line.x[i + 1], s.field.length_m);
    if (!(to_m >= from_m)) continue;  // this stretch lies beyond the field
    const auto steps = static_cast<std::size_t>(std::ceil((to_m - from_m) / kCurveCheckStep_m));
    for (std::size_t k = 0; k <= std::max<std::size_t>(steps, 1); ++k) {
      const double x_m = from_m + (to_m - from_m) * static_cast<double>(k) /
                                      static_cast<double>(std::max<std::size_t>(steps, 1));
      const double y_m = spline.valueAt(x_m);
      const double slope = spline.slopeAt(x_m);
      const double radius_m =
          std::pow(1.0 + slope * slope, 1.5) / std::abs(spline.secondDerivativeAt(x_m));
      const bool finite = std::isfinite(y_m) && std::isfinite(slope);
      const bool on_field =
          std::abs(y_m - s.sensorLateralOffset_m()) <= 0.5 * s.field.width_m - kWheelHalfTrack_m;
      if (finite && std::abs(slope) <= kMaxRowSlope && radius_m >= kMinRowTurningRadius_m &&
          on_field) {
        continue;
      }
      // Words only for the place that fails.
      std::ostringstream row;
      row << std::setprecision(17) << "field.line_csv: the spline between the surveyed points "
          << i + 1 << " and " << i + 2 << " (x_m " << line.x[i] << " and " << line.x[i + 1] << ")"
          << std::setprecision(6);
      std::ostringstream problem;
      if (!finite) {
        problem << " is not finite at x_m " << x_m;
      } else if (std::abs(slope) > kMaxRowSlope) {
        problem << " runs at a slope of " << slope << " at x_m " << x_m << " (y_m " << y_m
                << "); a row runs along the field, at most " << kMaxRowSlope
                << " (27 deg) from its x axis: are two points too close?";
      } else if (radius_m < kMinRowTurningRadius_m) {
        problem << " bends on a radius of " << radius_m << " m at x_m " << x_m
                << "; a tractor turns no tighter than " << kMinRowTurningRadius_m
                << " m: are two points too close?";
      }
      if (!problem.str().empty()) throw InputError(file, row.str() + problem.str());
      requireWheelsOnField(s, file, row.str() + " at x_m " + std::to_string(x_m), y_m,
                           "the field's centre line (y = 0)");
    }
  }
}

// The surveyed line must span the field and keep the tractor's wheels on
// the terrain, which is centred on y = 0 (checked at the surveyed points;
// the spline between them follows them closely).
void checkSurveyedLine(const Scenario& s) {
  const std::filesystem::path file = s.resolve(s.field.line_csv);
  const InterpolationTable line = readInterpolationTable(file, "x_m, y_m");
  std::ostringstream problem;
  if (s.field.meander_amplitude_mm != 0.0) {
    throw InputError(file,
                     "field.line_csv replaces the generated meander: "
                     "field.meander_amplitude_mm must be 0 with it");
  }
  if (line.x.front() > 0.0 || line.x.back() < s.field.length_m) {
    problem << "field.line_csv: x_m runs from " << line.x.front() << " to " << line.x.back()
            << " m, but the field is 0 to " << s.field.length_m
            << " m (field.length_m); the survey must cover it";
    throw InputError(file, problem.str());
  }
  for (std::size_t i = 0; i < line.x.size(); ++i) {
    std::ostringstream row;
    row << "field.line_csv: y_m " << line.y[i] << " at x_m " << line.x[i];
    requireWheelsOnField(s, file, row.str(), line.y[i], "the field's centre line (y = 0)");
  }
  checkSurveyedCurve(s, file, line);
}

// A measured terrain must be a raster in metres covering the whole field:
// reading it for the field's extent checks that.
void checkMeasuredTerrain(const Scenario& s) {
  const field::RowPlacement placement{s.field.terrain_origin_x_m, s.field.terrain_origin_y_m,
                                      s.field.terrain_heading_deg};
  const field::WorldRectangle extent{0.0, s.field.length_m, -0.5 * s.field.width_m,
                                     0.5 * s.field.width_m};
  // Read once: the run's field takes the same model (sharedElevationRaster).
  field::sharedElevationRaster(s.resolve(s.field.terrain), "field.terrain", placement, extent);
}

}  // namespace

std::filesystem::path Scenario::resolve(const std::string& path) const {
  const std::filesystem::path p(path);
  if (p.empty() || p.is_absolute()) return p;
  if (!base_dir.empty() && std::filesystem::exists(base_dir / p)) return base_dir / p;
  return std::filesystem::path(ROWSIM_DATA_DIR) / p;
}

std::vector<std::filesystem::path> Scenario::packageFolders() const {
  std::vector<std::filesystem::path> folders;
  std::istringstream in(models.package_path);
  std::string folder;
  while (std::getline(in, folder, ':')) {
    if (!folder.empty()) folders.push_back(std::filesystem::absolute(resolve(folder)));
  }
  return folders;
}

double Scenario::sensorLateralOffset_m() const {
  // Thesis: at the frame centre for the groove (and over the rig's V-model);
  // 300 mm left of it for a crop row, so that with rows 600 mm apart it
  // passes straight over the plants.
  const double default_mm =
      sim.type == SimType::kField && field.target == FieldTarget::kRow ? 300.0 : 0.0;
  return mmToM(sensor.lateral_offset_mm.value_or(default_mm));
}

Scenario defaultScenario() {
  Scenario s;
  s.name = "soybean_1.0_default";
  s.description = "Built-in default: soybean rows at 1.0 m/s, 20 m run";
  s.field.target = FieldTarget::kRow;
  s.tractor.speed_m_s = 1.0;
  return s;
}

void applyYaml(Scenario& s, const YAML::Node& root, const std::string& where) {
  if (!root.IsMap()) {
    throw InputError(where, "expected a mapping of scenario keys at the top level");
  }
  SeenKeys seen;
  applyMap(s, root, "", where, seen);
}

void applyValue(Scenario& s, const std::string& key, const YAML::Node& value,
                const std::string& where) {
  const KeySpec* spec = findKey(key);
  if (!spec) throw InputError(where, "unknown key '" + key + "' (see `rowsim keys`)");
  assign(s, *spec, value, where);
}

namespace {

// The 1-based line where a second YAML document starts, if there is one.
// At most two documents are parsed, so that no input can loop.
std::optional<int> lineOfSecondDocument(const std::string& text) {
  struct DocumentStarts : YAML::EventHandler {
    std::vector<int> lines;
    void OnDocumentStart(const YAML::Mark& mark) override { lines.push_back(mark.line + 1); }
    void OnDocumentEnd() override {}
    void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
    void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
    void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  const std::string&) override {}
    void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                         YAML::EmitterStyle::value) override {}
    void OnSequenceEnd() override {}
    void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                    YAML::EmitterStyle::value) override {}
    void OnMapEnd() override {}
  };
  std::istringstream in(text);
  YAML::Parser parser(in);
  DocumentStarts starts;
  if (!parser.HandleNextDocument(starts) || !parser.HandleNextDocument(starts)) return std::nullopt;
  return starts.lines.size() > 1 ? starts.lines[1] : 1;
}

// `text`, the content of `file`, as readYamlFile reads it.
YAML::Node parseYamlText(const std::string& text, const std::filesystem::path& file,
                         const std::string& what) {
  const auto byte = [&text](std::size_t i) { return static_cast<unsigned char>(text[i]); };
  if (text.size() >= 2 &&
      ((byte(0) == 0xFF && byte(1) == 0xFE) || (byte(0) == 0xFE && byte(1) == 0xFF))) {
    throw InputError(file, "is UTF-16 text (it begins with a UTF-16 byte-order mark); a " + what +
                               " file is UTF-8: save it as UTF-8");
  }
  if (const std::size_t nul = text.find('\0'); nul != std::string::npos) {
    throw InputError(file, "holds a NUL byte at offset " + std::to_string(nul) +
                               " (UTF-16 or binary data?); a " + what + " file is UTF-8 text");
  }
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) {
    throw InputError(file, "the " + what + " file is empty");
  }
  YAML::Node root;
  std::optional<int> second_document_line;
  try {
    root = YAML::Load(text);
    // yaml-cpp's Load silently drops whatever follows the first document.
    // (Not LoadAll: on a stray ',' after the first document it never ends.)
    second_document_line = lineOfSecondDocument(text);
  } catch (const YAML::Exception& e) {
    throw InputError(file.string() + ":" + std::to_string(e.mark.line + 1),
                     "invalid YAML: " + e.msg);
  }
  if (const std::optional<int> line = second_document_line) {
    throw InputError(file.string() + ":" + std::to_string(*line),
                     "a second YAML document (after '---'), or text after the first one; a " +
                         what + " file holds one document");
  }
  if (root.IsNull()) throw InputError(file, "the " + what + " file holds no keys");
  return root;
}

}  // namespace

YAML::Node readYamlFile(const std::filesystem::path& file, const std::string& what) {
  return parseYamlText(readInputFile(file, "a " + what + " file (YAML)"), file, what);
}

namespace {

// The scenario in `text`, the content of `file`.
Scenario parseScenario(const std::string& text, const std::filesystem::path& file,
                       const std::filesystem::path& origin) {
  const YAML::Node root = parseYamlText(text, file, "scenario");
  Scenario s;
  s.name = (origin.empty() ? file : origin).stem().string();
  s.source = std::filesystem::absolute(origin.empty() ? file : origin);
  s.base_dir = s.source.parent_path();
  applyYaml(s, root, file.string());
  if (!root["name"]) {
    const std::string problem = nameProblem(s.name);
    if (!problem.empty()) {
      throw InputError(file, "the scenario is named after its file, but '" + s.name +
                                 "' cannot name it: " + problem + "; add a `name:` key");
    }
  }
  validateScenario(s);
  return s;
}

// The scenario files this process has read, each with its text: a study
// reads its cases' files before it forks them (readCaseInputs), and each
// forked case takes a copy where its file holds the same text instead of
// parsing the YAML again (about a millisecond a case).
struct ReadScenario {
  std::filesystem::path file;    // absolute
  std::filesystem::path origin;  // absolute, or empty
  std::string text;
  Scenario scenario;
};

std::mutex read_scenarios_guard;
std::vector<ReadScenario>& readScenarios() {
  static std::vector<ReadScenario> read;
  return read;
}

}  // namespace

Scenario loadScenario(const std::filesystem::path& file, const std::filesystem::path& origin) {
  std::string text = readInputFile(file, "a scenario file (YAML)");
  const std::filesystem::path absolute_file = std::filesystem::absolute(file);
  const std::filesystem::path absolute_origin =
      origin.empty() ? origin : std::filesystem::absolute(origin);
  {
    const std::lock_guard<std::mutex> lock(read_scenarios_guard);
    for (const ReadScenario& read : readScenarios()) {
      if (read.file == absolute_file && read.origin == absolute_origin && read.text == text) {
        Scenario s = read.scenario;
        validateScenario(s);  // the files it names may have changed
        return s;
      }
    }
  }
  Scenario s = parseScenario(text, file, origin);
  const std::lock_guard<std::mutex> lock(read_scenarios_guard);
  readScenarios().push_back({absolute_file, absolute_origin, std::move(text), s});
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
  // Text and choices are taken as written (read as YAML, "c=d # e" would
  // lose its comment-like end and differ from what a sweep recorded); a seed
  // has its own rule.
  const bool as_written = std::visit(
      [](auto* value) {
        using T = std::remove_pointer_t<decltype(value)>;
        return std::is_same_v<T, std::string> || std::is_enum_v<T> ||
               std::is_same_v<T, std::uint64_t>;
      },
      spec->ref(s));
  YAML::Node value;
  if (as_written) {
    value = YAML::Node(text);
  } else {
    try {
      value = YAML::Load(text);
    } catch (const YAML::Exception& e) {
      throw InputError(where, "key '" + key + "': cannot parse '" + text + "': " + e.msg);
    }
  }
  assign(s, *spec, value, where);
}

std::string textProblem(const std::string& text) {
  if (text.find('\0') != std::string::npos) return "holds a NUL character";
  const std::size_t bad = firstInvalidUtf8(text);
  if (bad != std::string::npos) {
    return "is not valid UTF-8 (byte " + hexByte(text[bad]) + " at offset " + std::to_string(bad) +
           ")";
  }
  return "";
}

std::string nameProblem(const std::string& name) {
  const std::string rule = "a name must be 1 to " + std::to_string(kMaxNameLength) +
                           " letters, digits, '.', '_' or '-', not '.' or '..' (it names the "
                           "output folder)";
  if (name.empty()) return "it is empty; " + rule;
  if (name == "." || name == "..") return "'" + name + "' is a folder of its own; " + rule;
  if (name.size() > kMaxNameLength) {
    return "it is " + std::to_string(name.size()) + " characters long; " + rule;
  }
  for (const char c : name) {
    const bool plain = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                       c == '.' || c == '_' || c == '-';
    if (plain) continue;
    const std::string shown = c == ' '              ? std::string("a space")
                              : c > ' ' && c < 0x7f ? "'" + std::string(1, c) + "'"
                                                    : "the byte " + hexByte(c);
    return "it holds " + shown + "; " + rule;
  }
  return "";
}

void validateScenario(const Scenario& s) {
  const std::string where = s.source.empty() ? std::string("scenario") : s.source.string();
  auto require = [&](bool ok, const std::string& what) {
    if (!ok) throw InputError(where, what);
  };
  require(s.sensor.range_min_mm < s.sensor.range_max_mm,
          "sensor.range_min_mm must be below sensor.range_max_mm");
  checkTractorRoles(s, where);
  require(s.sensor.mount_height_mm > s.sensor.range_min_mm,
          "sensor.mount_height_mm must lie inside the measuring range (above sensor.range_min_mm)");
  require(s.hydraulics.v_min_v < s.hydraulics.v_max_v, "hydraulics.v_min_v must be below v_max_v");
  require(s.hydraulics.rod_mm < s.hydraulics.bore_mm, "hydraulics.rod_mm must be below bore_mm");
  require(s.hydraulics.spool_hysteresis_v < 2.0 * s.hydraulics.opening_v,
          "hydraulics.spool_hysteresis_v must be below twice opening_v (a wider loop would leave "
          "the spool open with no command)");
  require(s.implement.slide_coulomb_n <= s.implement.slide_static_n,
          "implement.slide_static_n must be at least slide_coulomb_n (breaking away takes more "
          "than sliding)");
  // The terrain is centred on the target line; the tractor's wheels run
  // about 0.7 m either side of the frame centre, which is offset from the
  // sensor by the lateral offset.
  require(std::abs(s.sensorLateralOffset_m()) + kWheelHalfTrack_m <= 0.5 * s.field.width_m,
          "field.width_m is too narrow for the tractor's wheels with this sensor.lateral_offset_mm "
          "(needs |offset| + 0.7 m <= width/2)");
  const double needed_m = s.tractor.run_up_m + s.tractor.run_length_m + 4.0;
  require(s.sim.type == SimType::kRig || s.field.length_m >= needed_m,
          "field.length_m must be at least tractor.run_up_m + tractor.run_length_m + 4 m "
          "(the tractor's length and the sensor's lead) = " +
              std::to_string(needed_m) + " m");
  require(s.field.unevenness == field::UnevennessClass::kNone || s.field.terrain.empty(),
          "field.unevenness generates the swells a measured field.terrain already holds: set "
          "one of them ('none' with a terrain)");
  require(s.driver.mode != DriverMode::kReplay || !s.driver.track_csv.empty(),
          "driver.mode 'replay' needs driver.track_csv");
  if (s.sim.type == SimType::kField && s.driver.mode == DriverMode::kReplay) checkReplayTrack(s);
  if (s.sim.type == SimType::kField && !s.field.line_csv.empty()) checkSurveyedLine(s);
  if (s.sim.type == SimType::kField && !s.field.plants_csv.empty()) checkSurveyedPlants(s);
  if (s.sim.type == SimType::kField && !s.field.terrain.empty()) checkMeasuredTerrain(s);
  require(s.sim.type != SimType::kRig || s.rig.target != RigTarget::kCropModel ||
              s.rig.motion != RigMotion::kStep,
          "rig.target 'crop_model' stands on the table and moves with it: rig.motion crank or "
          "trajectory (the step's sliding plate is made for the V-model)");
  require(s.rig.motion != RigMotion::kTrajectory || !s.rig.trajectory_csv.empty(),
          "rig.motion 'trajectory' needs rig.trajectory_csv");
  require(s.render.width_px % 2 == 0 && s.render.height_px % 2 == 0,
          "render.width_px and render.height_px must be even (H.264 yuv420p)");
  const std::vector<std::string> expectable = metrics::expectableMetricNames(s.runKind());
  for (const auto& [metric, bound] : s.expect) {
    if (std::find(expectable.begin(), expectable.end(), metric) == expectable.end()) {
      std::string known;
      for (const auto& m : expectable) known += " " + m;
      throw InputError(where,
                       "expect: unknown metric '" + metric + "' for this scenario; known:" + known);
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
          } else if constexpr (std::is_enum_v<T>) {
            value = spec.choices[static_cast<std::size_t>(*v)];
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
