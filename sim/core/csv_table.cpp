#include "sim/core/csv_table.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "sim/core/input_error.hpp"
#include "sim/core/input_file.hpp"

namespace rowsim {
namespace {

bool parseNumber(const std::string& text, double& value) {
  const char* begin = text.c_str();
  char* end = nullptr;
  value = std::strtod(begin, &end);
  if (end == begin) return false;
  while (*end != '\0' && std::isspace(static_cast<unsigned char>(*end))) ++end;
  return *end == '\0' && std::isfinite(value);
}

}  // namespace

double InterpolationTable::at(double x_value) const {
  if (x_value <= x.front()) return y.front();
  if (x_value >= x.back()) return y.back();
  const auto hi =
      static_cast<std::size_t>(std::upper_bound(x.begin(), x.end(), x_value) - x.begin());
  const std::size_t lo = hi - 1;
  const double f = (x_value - x[lo]) / (x[hi] - x[lo]);
  return (1.0 - f) * y[lo] + f * y[hi];
}

InterpolationTable readInterpolationTable(const std::filesystem::path& file,
                                          const std::string& columns) {
  std::istringstream in(readInputFile(file, "a CSV file (expected columns: " + columns + ")"));
  InterpolationTable table;
  std::string line;
  int line_number = 0;
  bool header_allowed = true;  // the first non-comment line may name the columns
  while (std::getline(in, line)) {
    ++line_number;
    const auto hash = line.find('#');
    if (hash != std::string::npos) line.erase(hash);
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const auto comma = line.find(',');
    const std::string where = file.string() + ":" + std::to_string(line_number);
    if (comma == std::string::npos) {
      throw InputError(where, "expected two comma-separated columns: " + columns);
    }
    double a = 0;
    double b = 0;
    const bool ok = parseNumber(line.substr(0, comma), a) && parseNumber(line.substr(comma + 1), b);
    if (!ok) {
      if (header_allowed) {
        header_allowed = false;
        continue;
      }
      throw InputError(where, "'" + line + "' is not two numbers (" + columns + ")");
    }
    header_allowed = false;
    if (!table.x.empty() && a <= table.x.back()) {
      throw InputError(where, "the first column must increase strictly");
    }
    table.x.push_back(a);
    table.y.push_back(b);
  }
  if (table.x.size() < 2) throw InputError(file, "needs at least two rows of " + columns);
  return table;
}

}  // namespace rowsim
