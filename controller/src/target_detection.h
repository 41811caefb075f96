// Step 2b: finds the crop row (or the groove) in one profile.
#ifndef ROWGUIDE_TARGET_DETECTION_H
#define ROWGUIDE_TARGET_DETECTION_H

#include <cstddef>
#include <vector>

#include "config.h"
#include "profile.h"
#include "soil_line.h"

namespace rowguide {

// The result of one face's detection, or why there was no target.
enum class DetectionOutcome {
  kFound,               // a plausible target was found
  kNoPoints,            // no valid sample in the face
  kTooFewSoilPoints,    // fewer than kMinSoilPoints points to fit the soil to
  kNoCandidate,         // no point lies beyond the threshold
  kTooFewTargetPoints,  // best candidate has fewer than min_points target points
  kWidthImplausible,    // best candidate is narrower than min_width_mm or wider than max_width_mm
  kOutsideWindow,       // best candidate's centre is farther than window_mm from the sensor centre
};

// A run of target points, bridged over gaps up to max_gap_mm. Sensor frame,
// + left; the right edge therefore has the smaller y.
struct TargetCandidate {
  double right_edge_y_m = 0.0;    // where the profile crosses the threshold on the right (m)
  double left_edge_y_m = 0.0;     // where it crosses on the left (m)
  double centre_y_m = 0.0;        // (right + left edge) / 2 (m)
  double width_m = 0.0;           // left - right edge (m)
  double area_m2 = 0.0;           // integral over y of the excess beyond the threshold (m^2)
  std::size_t target_points = 0;  // points beyond the threshold inside the run
  DetectionOutcome verdict = DetectionOutcome::kFound;  // kFound when plausible, else why not
};

struct Detection {
  DetectionOutcome outcome = DetectionOutcome::kNoPoints;
  // The chosen target when found; otherwise the largest rejected candidate
  // (meaningful only for the kTooFew/kWidth/kOutside outcomes).
  TargetCandidate target;
  SoilLine soil;                    // the fitted soil line (meaningful from kNoCandidate on)
  std::size_t candidate_count = 0;  // candidates seen, plausible or not

  bool found() const { return outcome == DetectionOutcome::kFound; }
};

// Fits the soil line, finds the candidates and picks the plausible one with
// the largest area, so that a small weed beside the row loses to the row.
// Edges are interpolated linearly between the neighbouring profile points
// where the excess crosses the threshold; a target that reaches the end of
// the profile takes its outermost point as edge. `profile` is sorted by y.
Detection detect_target(const std::vector<ProfilePoint>& profile, const Config& config);

}  // namespace rowguide

#endif  // ROWGUIDE_TARGET_DETECTION_H
