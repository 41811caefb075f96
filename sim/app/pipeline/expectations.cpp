#include "sim/app/pipeline/expectations.hpp"

#include <sstream>

namespace rowsim::app {

std::string ExpectationFailure::sentence() const {
  std::ostringstream what;
  switch (which) {
    case Which::kNotMeasured:
      what << metric << " was not measured";
      break;
    case Which::kBelowMin:
      what << metric << " = " << *value << " is below its minimum " << *bound;
      break;
    case Which::kAboveMax:
      what << metric << " = " << *value << " is above its maximum " << *bound;
      break;
  }
  return what.str();
}

nlohmann::json ExpectationFailure::toJson() const {
  const char* side = which == Which::kNotMeasured ? "not measured"
                     : which == Which::kBelowMin  ? "min"
                                                  : "max";
  return {{"metric", metric},
          {"which", side},
          {"value", value ? nlohmann::json(*value) : nlohmann::json(nullptr)},
          {"bound", bound ? nlohmann::json(*bound) : nlohmann::json(nullptr)}};
}

std::vector<ExpectationFailure> checkExpectations(const scenario::Scenario& s,
                                                  const nlohmann::json& metrics) {
  using Which = ExpectationFailure::Which;
  std::vector<ExpectationFailure> failed;
  for (const auto& [name, bound] : s.expect) {
    if (!metrics.contains(name) || !metrics[name].is_number()) {
      failed.push_back({name, Which::kNotMeasured, std::nullopt, std::nullopt});
      continue;
    }
    const double value = metrics[name].get<double>();
    if (bound.min && value < *bound.min) {
      failed.push_back({name, Which::kBelowMin, value, bound.min});
    } else if (bound.max && value > *bound.max) {
      failed.push_back({name, Which::kAboveMax, value, bound.max});
    }
  }
  return failed;
}

}  // namespace rowsim::app
