#include "sim/app/commands/metrics_table.hpp"

#include <iomanip>
#include <sstream>

namespace rowsim::app {

std::string metricsTable(const nlohmann::json& summary) {
  std::ostringstream out;
  const nlohmann::json& scenario = summary.at("scenario");
  out << scenario.value("name", "") << "  (seed " << summary.value("seed", 0) << ")\n";
  const nlohmann::json& expect = scenario.value("expect", nlohmann::json::object());
  for (const auto& [name, value] : summary.at("metrics").items()) {
    if (!value.is_number()) continue;
    out << "  " << std::left << std::setw(32) << name << std::right << std::setw(12);
    if (value.is_number_integer()) {
      out << value.get<long long>();
    } else {
      out << std::fixed << std::setprecision(3) << value.get<double>();
    }
    if (expect.contains(name)) {
      const auto& b = expect[name];
      out << "   expect";
      if (b.contains("min")) out << " >= " << b["min"].get<double>();
      if (b.contains("max")) out << " <= " << b["max"].get<double>();
    }
    out << "\n";
  }
  for (const auto& note : summary.at("metrics").value("notes", nlohmann::json::array())) {
    out << "  note: " << note.get<std::string>() << "\n";
  }
  return out.str();
}

}  // namespace rowsim::app
