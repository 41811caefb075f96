// Step 1: the face's samples as a cross-section profile of soil and crop.
#ifndef ROWGUIDE_PROFILE_H
#define ROWGUIDE_PROFILE_H

#include <cstddef>
#include <vector>

#include "sample.h"

namespace rowguide {

// A point of the cross-section, sensor frame.
struct ProfilePoint {
  // Lateral position rel. to the sensor centre (m), + left.
  double y_m = 0.0;
  // Height above the nominal soil plane, mount_height_m below the mirror (m), + up.
  double height_m = 0.0;
};

// y = L sin(alpha), height = mount_height_m - L cos(alpha) for every valid
// sample with a finite, positive range and a finite angle; invalid samples
// are skipped. The points are sorted by y (stable, so points on a vertical
// wall keep the sweep's order), whichever way the mirror swept.
// `points` is cleared and refilled, so a caller can reuse its capacity.
void build_profile(const Sample* samples, std::size_t count, double mount_height_m,
                   std::vector<ProfilePoint>* points);

}  // namespace rowguide

#endif  // ROWGUIDE_PROFILE_H
