#include "sim/field/elevation_model.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <utility>

namespace rowsim::field {

ElevationModel::ElevationModel(int columns, int rows, std::vector<float> heights_m,
                               PixelPlacement world_to_pixel)
    : columns_(columns),
      rows_(rows),
      heights_m_(std::move(heights_m)),
      world_to_pixel_(world_to_pixel) {
  if (columns_ < 2 || rows_ < 2 ||
      heights_m_.size() != static_cast<std::size_t>(columns_) * static_cast<std::size_t>(rows_)) {
    throw std::invalid_argument("ElevationModel: needs at least 2 x 2 heights, columns x rows");
  }
}

double ElevationModel::lowest_m() const {
  return *std::min_element(heights_m_.begin(), heights_m_.end());
}

double ElevationModel::height_m(double x_m, double y_m) const {
  const PixelPlacement& p = world_to_pixel_;
  const double column = std::clamp(p.column_0 + p.column_per_x * x_m + p.column_per_y * y_m, 0.0,
                                   static_cast<double>(columns_ - 1));
  const double row = std::clamp(p.row_0 + p.row_per_x * x_m + p.row_per_y * y_m, 0.0,
                                static_cast<double>(rows_ - 1));
  // The cell's lower corner, kept one short of the last pixel so that the
  // edge itself interpolates with weight 1 on it.
  const int c = std::min(static_cast<int>(column), columns_ - 2);
  const int r = std::min(static_cast<int>(row), rows_ - 2);
  const double fc = column - c;
  const double fr = row - r;
  const auto at = [this](int cc, int rr) {
    return static_cast<double>(heights_m_[static_cast<std::size_t>(rr) * columns_ + cc]);
  };
  const double lower = at(c, r) + fc * (at(c + 1, r) - at(c, r));
  const double upper = at(c, r + 1) + fc * (at(c + 1, r + 1) - at(c, r + 1));
  return lower + fr * (upper - lower);
}

}  // namespace rowsim::field
