#pragma once
// A scenario's `expect` block checked against a run's metrics. A failure is
// kept as data (metric, value, bound, which side) for the report and
// summary.json, and written as a sentence for people.

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "sim/scenario/scenario.hpp"

namespace rowsim::app {

struct ExpectationFailure {
  enum class Which { kNotMeasured, kBelowMin, kAboveMax };
  std::string metric;  // a name from sim/metrics/metric_table.hpp
  Which which;
  std::optional<double> value;  // in the metric's unit; none when not measured
  std::optional<double> bound;  // the min or max that was missed, in the metric's unit

  // "tractor_rms_mm = 61 is above its maximum 60".
  std::string sentence() const;
  // {metric, which: "not measured" | "min" | "max", value, bound}, nulls where none.
  nlohmann::json toJson() const;
};

std::vector<ExpectationFailure> checkExpectations(const scenario::Scenario& s,
                                                  const nlohmann::json& metrics);

}  // namespace rowsim::app
