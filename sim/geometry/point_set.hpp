#pragma once
// Measures of a set of points in a plane.

#include <Eigen/Core>
#include <vector>

namespace rowsim::geometry {

// The largest squared distance between two of `points` [m^2; 0 for fewer
// than two], exactly the double that trying every pair i < j with
// (points[i] - points[j]).squaredNorm() gives, bit for bit, at a fraction
// of its n^2 / 2 pairs for a compact set (a plant's hundreds of blade
// points).
double largestSquaredDistance_m2(const std::vector<Eigen::Vector2d>& points);

}  // namespace rowsim::geometry
