// Step 2a: a robust estimate of the soil surface across one profile.
//
// Why a fitted line and not the nominal soil plane: harrowed soil is rough
// (RMS several mm), the sensor's true height varies by tens of mm as the
// implement rides, and when the implement rolls the soil looks tilted in the
// sensor frame. A straight line across the +-0.2 m swath absorbs offset and
// tilt; the roughness averages out over the many soil points.
//
// Why it is robust: the target must not pull the line, even a canopy that
// covers more than half the swath. Two stages:
//  1. Consensus. Every line through two profile points (of an evenly spaced
//     subset, at least a quarter of the profile's width apart) is scored:
//     +1 for each point within half the threshold of it, -2 for each point
//     farther than that on the NON-target side (below it in row mode, above
//     it in groove mode), where soil has little: the top of a wide canopy
//     gathers many points but has all the soil below it. The best-scoring
//     line starts stage 2. (A plain least-squares start is pulled up to
//     40 mm by a 250 mm canopy near the swath's edge, enough to hide it.)
//  2. Refinement. A least-squares line, refitted on the points that are NOT
//     beyond the threshold on the target side, until that set of soil points
//     stops changing. Points on the non-target side are never excluded: they
//     are soil, possibly rough, and a furrow beside a row must not become
//     the reference.
#ifndef ROWGUIDE_SOIL_LINE_H
#define ROWGUIDE_SOIL_LINE_H

#include <cstddef>
#include <optional>
#include <vector>

#include "profile.h"

namespace rowguide {

// Which side of the soil the target lies on.
enum class TargetSide {
  kAbove,  // crop canopy (row mode)
  kBelow,  // V-groove (groove mode)
};

// The soil surface in the sensor frame: height(y) = height_at_centre_m + slope * y.
struct SoilLine {
  double height_at_centre_m = 0.0;  // soil height at y = 0 above the nominal plane (m), + up
  double slope = 0.0;               // d height / d y (m/m), + rising toward the left

  double height_at(double y_m) const { return height_at_centre_m + slope * y_m; }
};

// Fewest soil points that define the line with redundancy (a line has two
// unknowns; with fewer than five points one clod or dropout decides it).
inline constexpr std::size_t kMinSoilPoints = 5;

// How far a point lies beyond the soil line toward the target side (m):
// positive above the line in row mode, below it in groove mode.
double excess_m(const ProfilePoint& point, const SoilLine& soil, TargetSide side);

// The robust soil line described above, or nothing when fewer than
// kMinSoilPoints points are soil (too few valid samples to tell soil from
// target). `points` sorted by y; threshold_m is the target threshold (m, > 0).
std::optional<SoilLine> fit_soil_line(const std::vector<ProfilePoint>& points, TargetSide side,
                                      double threshold_m);

}  // namespace rowguide

#endif  // ROWGUIDE_SOIL_LINE_H
