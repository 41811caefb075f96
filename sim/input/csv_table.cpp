#include "sim/input/csv_table.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "sim/core/input_error.hpp"
#include "sim/input/input_file.hpp"
#include "sim/input/name_list.hpp"
#include "sim/os/interrupt.hpp"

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

std::string joinNames(const std::vector<std::string>& names) {
  std::string joined;
  for (const std::string& name : names) joined += (joined.empty() ? "" : ", ") + name;
  return joined;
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
    throwIfInterrupted();  // a table of a million rows takes seconds: SIGINT must not wait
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

NamedColumns readNamedColumns(const std::filesystem::path& file, const std::string& what,
                              const std::vector<std::string>& required,
                              const std::vector<std::string>& optional) {
  const std::string expected = "columns " + joinNames(required) +
                               (optional.empty() ? "" : ", optionally " + joinNames(optional));
  std::istringstream in(readInputFile(file, "a CSV file of " + what + " (" + expected + ")"));
  NamedColumns table;
  std::vector<std::string> header;
  std::string line;
  int line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    throwIfInterrupted();  // a table of a million rows takes seconds: SIGINT must not wait
    const auto hash = line.find('#');
    if (hash != std::string::npos) line.erase(hash);
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const std::string where = file.string() + ":" + std::to_string(line_number);
    const std::vector<std::string> fields = splitList(line);
    if (header.empty()) {
      header = fields;
      for (const std::string& name : header) {
        const bool known = std::find(required.begin(), required.end(), name) != required.end() ||
                           std::find(optional.begin(), optional.end(), name) != optional.end();
        if (!known) {
          throw InputError(where,
                           "unknown column '" + name + "' in the header; expected " + expected);
        }
        if (table.has(name)) throw InputError(where, "column '" + name + "' is named twice");
        table.columns[name];
      }
      for (const std::string& name : required) {
        if (!table.has(name)) {
          throw InputError(where, "the header has no column '" + name + "'; expected " + expected);
        }
      }
      continue;
    }
    if (fields.size() != header.size()) {
      throw InputError(where, std::to_string(fields.size()) + " fields where the header names " +
                                  std::to_string(header.size()));
    }
    for (std::size_t i = 0; i < fields.size(); ++i) {
      double value = 0;
      if (!parseNumber(fields[i], value)) {
        throw InputError(where,
                         "'" + fields[i] + "' in column " + header[i] + " is not a finite number");
      }
      table.columns[header[i]].push_back(value);
    }
    table.lines.push_back(line_number);
  }
  if (table.rows() == 0) throw InputError(file, "has no rows of " + what + " (" + expected + ")");
  return table;
}

}  // namespace rowsim
