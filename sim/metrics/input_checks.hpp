// Argument checks shared by the metrics functions. Each throws
// std::invalid_argument with a message that names the calling function
// (`where`) and the offending argument, so a bad trace from the simulator
// is reported, not turned into a silent NaN or an out-of-range read.
// Internal to rowsim_metrics: not part of its public API.
#pragma once

#include <string>
#include <vector>

namespace rowsim::metrics::detail {

void requireSize(const std::string& where, const char* name, const std::vector<double>& values,
                 std::size_t min_size);
void requireSameSize(const std::string& where, const char* name_a, const std::vector<double>& a,
                     const char* name_b, const std::vector<double>& b);
void requireFinite(const std::string& where, const char* name, const std::vector<double>& values);
void requireStrictlyAscending(const std::string& where, const char* name,
                              const std::vector<double>& values);
void requireFinite(const std::string& where, const char* name, double value);
void requirePositive(const std::string& where, const char* name, double value);
void requireNonNegative(const std::string& where, const char* name, double value);

}  // namespace rowsim::metrics::detail
