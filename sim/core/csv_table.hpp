#pragma once
// Two-column numeric tables from CSV files (a replayed tractor track, a rig
// trajectory). A header line is allowed; '#' starts a comment.

#include <filesystem>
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

}  // namespace rowsim
