#pragma once
// The metrics of a run as a short text table for the terminal.

#include <nlohmann/json.hpp>
#include <string>

namespace rowsim::app {

std::string metricsTable(const nlohmann::json& summary);

}  // namespace rowsim::app
