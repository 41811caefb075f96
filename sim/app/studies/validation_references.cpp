#include "sim/app/studies/validation_references.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <iomanip>
#include <set>
#include <sstream>
#include <stdexcept>

#include "sim/core/input_error.hpp"
#include "sim/scenario/load.hpp"

#ifndef ROWSIM_DATA_DIR
#error "ROWSIM_DATA_DIR must name the repository root"
#endif

namespace rowsim::app {
namespace {

const std::set<std::string> kBandFields = {"band", "band_plus_minus", "band_times"};

double number(const YAML::Node& node, const std::string& where) {
  try {
    return node.as<double>();
  } catch (const YAML::Exception&) {
    throw InputError(where, "expected a number");
  }
}

std::pair<double, double> pair(const YAML::Node& node, const std::string& where) {
  if (!node.IsSequence() || node.size() != 2) throw InputError(where, "expected [a, b]");
  return {number(node[0], where), number(node[1], where)};
}

// band: [min, max]; band_plus_minus: d (thesis +- d); band_times: [a, b]
// (a x thesis, b x thesis). The arithmetic is the one the bands were
// written with, so the limits are the same doubles.
void readBand(const std::string& key, const YAML::Node& value, const std::string& where,
              ReferenceRow& row) {
  if (key == "band") {
    const auto [lo, hi] = pair(value, where);
    row.band_min = lo;
    row.band_max = hi;
    return;
  }
  if (!row.thesis) throw InputError(where, key + " needs a thesis number");
  if (key == "band_plus_minus") {
    const double d = number(value, where);
    row.band_min = *row.thesis - d;
    row.band_max = *row.thesis + d;
  } else {
    const auto [a, b] = pair(value, where);
    row.band_min = a * *row.thesis;
    row.band_max = b * *row.thesis;
  }
}

ReferenceRow readRow(const YAML::Node& node, const std::string& where) {
  if (!node.IsMap()) throw InputError(where, "expected a mapping");
  ReferenceRow row;
  std::map<std::string, std::string*> text = {{"id", &row.id},
                                              {"experiment", &row.experiment},
                                              {"source", &row.source},
                                              {"quantity", &row.quantity},
                                              {"run", &row.run},
                                              {"metric", &row.metric},
                                              {"thesis_text", &row.thesis_text},
                                              {"thesis_note", &row.thesis_note},
                                              {"band_text", &row.band_text}};
  for (const auto& entry : node) {
    const std::string key = entry.first.as<std::string>();
    const std::string at = where + "." + key;
    if (text.count(key) > 0) {
      *text[key] = entry.second.as<std::string>();
    } else if (key == "check") {
      const std::string name = entry.second.as<std::string>();
      const auto known = std::find(kCheckNames.begin(), kCheckNames.end(), name);
      if (known == kCheckNames.end()) {
        std::string choices;
        for (const std::string& c : kCheckNames) choices += (choices.empty() ? "" : ", ") + c;
        throw InputError(at, "unknown check '" + name + "'; expected one of " + choices);
      }
      row.check = static_cast<Check>(known - kCheckNames.begin());
    } else if (key == "thesis") {
      row.thesis = number(entry.second, at);
    } else if (key == "runs") {
      if (!entry.second.IsSequence()) throw InputError(at, "expected a list of run keys");
      for (const auto& r : entry.second) row.runs.push_back(r.as<std::string>());
    } else if (kBandFields.count(key) == 0) {
      row.parameters[key] = number(entry.second, at);
    }
  }
  // Bands last: band_plus_minus and band_times need the thesis number.
  for (const std::string& key : kBandFields) {
    if (node[key]) readBand(key, node[key], where + "." + key, row);
  }
  for (const char* required : {"id", "experiment", "source", "quantity", "check"}) {
    if (!node[required]) throw InputError(where, std::string("missing ") + required);
  }
  if (!row.thesis && row.thesis_text.empty())
    throw InputError(where, "needs thesis or thesis_text");
  return row;
}

const ReferenceRun* findRun(const std::vector<ReferenceRun>& runs, const std::string& key) {
  for (const ReferenceRun& run : runs) {
    if (run.key == key) return &run;
  }
  return nullptr;
}

BeyondRuns readBeyond(const YAML::Node& node, const std::vector<ReferenceRun>& runs,
                      const std::string& where) {
  if (!node.IsMap()) throw InputError(where, "expected a mapping");
  for (const char* required : {"seeds_at_most", "speeds_m_s", "targets"}) {
    if (!node[required]) throw InputError(where, std::string("missing ") + required);
  }
  BeyondRuns beyond;
  const double seeds = number(node["seeds_at_most"], where + ".seeds_at_most");
  if (seeds < 1 || seeds != static_cast<int>(seeds))
    throw InputError(where + ".seeds_at_most", "expected a whole number of seeds, at least 1");
  beyond.seeds_at_most = static_cast<int>(seeds);
  const YAML::Node& speeds = node["speeds_m_s"];
  if (!speeds.IsSequence() || speeds.size() == 0)
    throw InputError(where + ".speeds_m_s", "expected a list of travel speeds [m/s]");
  for (const auto& speed : speeds) {
    const double v = number(speed, where + ".speeds_m_s");
    // tractor.speed_m_s's range (sim/scenario/schema.cpp).
    if (!(v > 0.0 && v <= 3.5))
      throw InputError(where + ".speeds_m_s", "expected speeds in (0, 3.5] m/s");
    beyond.speeds_m_s.push_back(speed.as<std::string>());
  }
  const YAML::Node& targets = node["targets"];
  if (!targets.IsMap() || targets.size() == 0)
    throw InputError(where + ".targets", "expected target: run key pairs");
  for (const auto& entry : targets) {
    const std::string target = entry.first.as<std::string>();
    const std::string key = entry.second.as<std::string>();
    if (findRun(runs, key) == nullptr)
      throw InputError(where + ".targets." + target, "'" + key + "' is not one of runs");
    beyond.targets.emplace_back(target, key);
  }
  return beyond;
}

Requirements readRequirements(const YAML::Node& node, const BeyondRuns& beyond,
                              const std::string& where) {
  if (!node.IsMap()) throw InputError(where, "expected a mapping");
  for (const char* required : {"speed_m_s", "actuator_speed_text", "tracking_band_hz"}) {
    if (!node[required]) throw InputError(where, std::string("missing ") + required);
  }
  Requirements req;
  req.speed_m_s = node["speed_m_s"].as<std::string>();
  if (std::find(beyond.speeds_m_s.begin(), beyond.speeds_m_s.end(), req.speed_m_s) ==
      beyond.speeds_m_s.end())
    throw InputError(where + ".speed_m_s", "expected one of beyond.speeds_m_s, as written there");
  req.actuator_speed_text = node["actuator_speed_text"].as<std::string>();
  const auto [lo, hi] = pair(node["tracking_band_hz"], where + ".tracking_band_hz");
  if (!(lo > 0.0 && hi > lo))
    throw InputError(where + ".tracking_band_hz", "expected [from, to] Hz with 0 < from < to");
  req.tracking_band_lo_hz = lo;
  req.tracking_band_hi_hz = hi;
  return req;
}

}  // namespace

std::string shortNumber(double value, int significant_digits) {
  std::ostringstream out;
  out << std::setprecision(significant_digits) << value;
  return out.str();
}

std::string ReferenceRow::thesisShown() const {
  if (!thesis_text.empty()) return thesis_text;
  const std::string shown = shortNumber(*thesis);
  return thesis_note.empty() ? shown : shown + " (" + thesis_note + ")";
}

std::string ReferenceRow::bandShown() const {
  if (!band_text.empty()) return band_text;
  if (hasBand()) return "[" + shortNumber(*band_min) + ", " + shortNumber(*band_max) + "]";
  return "—";
}

double ReferenceRow::parameter(const std::string& name) const {
  const auto it = parameters.find(name);
  if (it == parameters.end()) {
    throw std::out_of_range("thesis reference " + id + " has no " + name);
  }
  return it->second;
}

ThesisReferences loadReferences(const std::filesystem::path& file) {
  const YAML::Node root = scenario::readYamlFile(file, "thesis reference");
  for (const char* required :
       {"runs", "step_grid", "frequency_response", "beyond", "requirements", "rows"}) {
    if (!root[required]) throw InputError(file, std::string("missing ") + required);
  }
  const std::filesystem::path scenarios = file.parent_path().parent_path();
  ThesisReferences refs;
  try {
    for (const auto& entry : root["runs"]) {
      ReferenceRun run{entry.first.as<std::string>(),
                       scenarios / entry.second["scenario"].as<std::string>(),
                       {}};
      if (entry.second["set"]) run.sets = entry.second["set"].as<std::vector<std::string>>();
      refs.runs.push_back(run);
    }
    refs.step_grid = scenarios / root["step_grid"].as<std::string>();
    refs.frequency_response = scenarios / root["frequency_response"].as<std::string>();
  } catch (const YAML::Exception& e) {
    throw InputError(file, std::string("runs: ") + e.what());
  }
  try {
    refs.beyond = readBeyond(root["beyond"], refs.runs, file.string() + ": beyond");
    refs.requirements =
        readRequirements(root["requirements"], refs.beyond, file.string() + ": requirements");
  } catch (const YAML::Exception& e) {
    throw InputError(file, std::string("beyond, requirements: ") + e.what());
  }
  std::set<std::string> ids;
  for (std::size_t i = 0; i < root["rows"].size(); ++i) {
    const std::string where = file.string() + ": rows[" + std::to_string(i) + "]";
    try {
      refs.rows.push_back(readRow(root["rows"][i], where));
    } catch (const YAML::Exception& e) {
      throw InputError(where, e.what());
    }
    if (!ids.insert(refs.rows.back().id).second) throw InputError(where, "id used twice");
  }
  return refs;
}

const ReferenceRow& referenceRow(const std::vector<ReferenceRow>& rows, const std::string& id) {
  for (const ReferenceRow& row : rows) {
    if (row.id == id) return row;
  }
  throw std::out_of_range("no thesis reference " + id);
}

std::filesystem::path thesisReferencesFile() {
  return std::filesystem::path(ROWSIM_DATA_DIR) / "scenarios" / "validation" /
         "thesis_references.yaml";
}

ThesisBodePoint thesisBodePoint(const std::vector<ReferenceRow>& rows) {
  const ReferenceRow& frequency = referenceRow(rows, "bode.bandwidth");
  const double f_hz = *frequency.thesis;
  const double gain_db = *referenceRow(rows, "bode.gain_at_bandwidth").thesis;
  const double lag_deg = *referenceRow(rows, "bode.phase_lag_at_bandwidth").thesis;
  const std::string label = "thesis (" + frequency.source + "): " + shortNumber(gain_db) +
                            " dB at " + shortNumber(f_hz) + " Hz, " + shortNumber(lag_deg) + " deg";
  return {{f_hz, gain_db, lag_deg}, label};
}

}  // namespace rowsim::app
