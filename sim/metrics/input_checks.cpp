#include "sim/metrics/input_checks.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace rowsim::metrics::detail {
namespace {

[[noreturn]] void fail(const std::string& where, const std::string& what) {
  throw std::invalid_argument(where + ": " + what);
}

std::string str(double value) {
  std::ostringstream out;
  out.precision(10);
  out << value;
  return out.str();
}

}  // namespace

void requireSize(const std::string& where, const char* name, const std::vector<double>& values,
                 std::size_t min_size) {
  if (values.size() < min_size) {
    fail(where, std::string(name) + " needs at least " + std::to_string(min_size) +
                    " values, got " + std::to_string(values.size()));
  }
}

void requireSameSize(const std::string& where, const char* name_a, const std::vector<double>& a,
                     const char* name_b, const std::vector<double>& b) {
  if (a.size() != b.size()) {
    fail(where, std::string(name_a) + " has " + std::to_string(a.size()) + " values but " + name_b +
                    " has " + std::to_string(b.size()));
  }
}

void requireFinite(const std::string& where, const char* name, const std::vector<double>& values) {
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!std::isfinite(values[i])) {
      fail(where, std::string(name) + "[" + std::to_string(i) + "] is not finite (" +
                      str(values[i]) + ")");
    }
  }
}

void requireStrictlyAscending(const std::string& where, const char* name,
                              const std::vector<double>& values) {
  for (std::size_t i = 1; i < values.size(); ++i) {
    if (!(values[i] > values[i - 1])) {
      fail(where, std::string(name) + " must be strictly ascending, but " + name + "[" +
                      std::to_string(i) + "] = " + str(values[i]) + " follows " +
                      str(values[i - 1]));
    }
  }
}

void requireFinite(const std::string& where, const char* name, double value) {
  if (!std::isfinite(value)) {
    fail(where, std::string(name) + " is not finite (" + str(value) + ")");
  }
}

void requirePositive(const std::string& where, const char* name, double value) {
  if (!(std::isfinite(value) && value > 0.0)) {
    fail(where, std::string(name) + " must be positive and finite, got " + str(value));
  }
}

void requireNonNegative(const std::string& where, const char* name, double value) {
  if (!(std::isfinite(value) && value >= 0.0)) {
    fail(where, std::string(name) + " must be non-negative and finite, got " + str(value));
  }
}

}  // namespace rowsim::metrics::detail
