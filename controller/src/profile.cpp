#include "profile.h"

#include <algorithm>
#include <cmath>

namespace rowguide {

void build_profile(const Sample* samples, std::size_t count, double mount_height_m,
                   std::vector<ProfilePoint>* points) {
  points->clear();
  for (std::size_t i = 0; i < count; ++i) {
    const Sample& sample = samples[i];
    // A sensor flagging a sample valid with a non-finite or non-positive
    // range is broken for that sample; treat it like a dropout.
    const bool usable = sample.valid && std::isfinite(sample.angle_rad) &&
                        std::isfinite(sample.range_m) && sample.range_m > 0.0;
    if (!usable) continue;
    points->push_back({sample.range_m * std::sin(sample.angle_rad),
                       mount_height_m - sample.range_m * std::cos(sample.angle_rad)});
  }
  std::stable_sort(points->begin(), points->end(),
                   [](const ProfilePoint& a, const ProfilePoint& b) { return a.y_m < b.y_m; });
}

}  // namespace rowguide
