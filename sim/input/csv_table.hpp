#pragma once
// Numeric tables from CSV files: two-column interpolation tables (a replayed
// tractor track, a rig trajectory, a surveyed line), where a header line is
// allowed, and tables of named columns (surveyed plants), where it is
// required. '#' starts a comment.

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace rowsim {

struct InterpolationTable {
  std::vector<double> x;  // first column, strictly ascending
  std::vector<double> y;  // second column
  // Linear interpolation, held at the ends.
  double at(double x_value) const;
};

// Throws InputError naming the file and line on a missing file, a
// malformed number, fewer than two rows or a first column that does not
// ascend. `columns` names the two columns for the messages ("t_s, target_y_m").
InterpolationTable readInterpolationTable(const std::filesystem::path& file,
                                          const std::string& columns);

// A table whose first line names its columns, each row a number per column.
struct NamedColumns {
  std::map<std::string, std::vector<double>> columns;  // by header name, every row
  std::vector<int> lines;                              // each row's line in the file (1-based)
  std::size_t rows() const { return lines.size(); }
  bool has(const std::string& name) const { return columns.count(name) > 0; }
};

// Throws InputError naming the file (and line) on a missing file, a header
// without every `required` column or with a column neither required nor in
// `optional` (or named twice), a row with another number of fields or a
// field that is not a finite number, and a table without rows. `what`
// describes the file for the messages ("surveyed plants").
NamedColumns readNamedColumns(const std::filesystem::path& file, const std::string& what,
                              const std::vector<std::string>& required,
                              const std::vector<std::string>& optional);

}  // namespace rowsim
