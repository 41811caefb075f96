#include "target_detection.h"

#include <cmath>

namespace rowguide {
namespace {

constexpr double kMetresPerMm = 1e-3;

// The lateral position where the excess crosses threshold_m between a
// non-target point `outside` and a target point `inside`.
double threshold_crossing_y_m(const ProfilePoint& outside, double outside_excess_m,
                              const ProfilePoint& inside, double inside_excess_m,
                              double threshold_m) {
  const double fraction = (threshold_m - outside_excess_m) / (inside_excess_m - outside_excess_m);
  return outside.y_m + fraction * (inside.y_m - outside.y_m);
}

DetectionOutcome judge(const TargetCandidate& candidate, const Config& config) {
  if (candidate.target_points < static_cast<std::size_t>(config.min_points)) {
    return DetectionOutcome::kTooFewTargetPoints;
  }
  if (candidate.width_m < config.min_width_mm * kMetresPerMm ||
      candidate.width_m > config.max_width_mm * kMetresPerMm) {
    return DetectionOutcome::kWidthImplausible;
  }
  if (std::abs(candidate.centre_y_m) > config.window_mm * kMetresPerMm) {
    return DetectionOutcome::kOutsideWindow;
  }
  return DetectionOutcome::kFound;
}

// The candidate made of profile points first..last (first and last are
// target points).
TargetCandidate make_candidate(const std::vector<ProfilePoint>& profile,
                               const std::vector<double>& excess_m, std::size_t first,
                               std::size_t last, double threshold_m) {
  TargetCandidate candidate;
  candidate.right_edge_y_m = profile[first].y_m;
  if (first > 0 && excess_m[first - 1] <= threshold_m) {
    candidate.right_edge_y_m = threshold_crossing_y_m(profile[first - 1], excess_m[first - 1],
                                                      profile[first], excess_m[first], threshold_m);
  }
  candidate.left_edge_y_m = profile[last].y_m;
  if (last + 1 < profile.size() && excess_m[last + 1] <= threshold_m) {
    candidate.left_edge_y_m = threshold_crossing_y_m(profile[last + 1], excess_m[last + 1],
                                                     profile[last], excess_m[last], threshold_m);
  }
  candidate.centre_y_m = 0.5 * (candidate.right_edge_y_m + candidate.left_edge_y_m);
  candidate.width_m = candidate.left_edge_y_m - candidate.right_edge_y_m;

  // Trapezoids over (right edge, 0), the run's points, (left edge, 0); a
  // bridged non-target point contributes nothing beyond the threshold.
  double previous_y_m = candidate.right_edge_y_m;
  double previous_beyond_m = 0.0;
  for (std::size_t i = first; i <= last; ++i) {
    const double beyond_m = excess_m[i] > threshold_m ? excess_m[i] - threshold_m : 0.0;
    candidate.area_m2 += 0.5 * (previous_beyond_m + beyond_m) * (profile[i].y_m - previous_y_m);
    candidate.target_points += excess_m[i] > threshold_m ? 1 : 0;
    previous_y_m = profile[i].y_m;
    previous_beyond_m = beyond_m;
  }
  candidate.area_m2 += 0.5 * previous_beyond_m * (candidate.left_edge_y_m - previous_y_m);
  return candidate;
}

}  // namespace

Detection detect_target(const std::vector<ProfilePoint>& profile, const Config& config) {
  Detection detection;
  if (profile.empty()) return detection;  // kNoPoints

  const TargetSide side = config.mode == Mode::kGroove ? TargetSide::kBelow : TargetSide::kAbove;
  const double threshold_m = config.threshold_mm * kMetresPerMm;
  const auto soil = fit_soil_line(profile, side, threshold_m);
  if (!soil) {
    detection.outcome = DetectionOutcome::kTooFewSoilPoints;
    return detection;
  }
  detection.soil = *soil;

  std::vector<double> excess(profile.size());
  for (std::size_t i = 0; i < profile.size(); ++i) excess[i] = excess_m(profile[i], *soil, side);

  const double max_gap_m = config.max_gap_mm * kMetresPerMm;
  bool have_best_plausible = false;
  bool have_best_rejected = false;
  TargetCandidate best_plausible;
  TargetCandidate best_rejected;
  const auto consider = [&](std::size_t first, std::size_t last) {
    TargetCandidate candidate = make_candidate(profile, excess, first, last, threshold_m);
    candidate.verdict = judge(candidate, config);
    ++detection.candidate_count;
    const bool plausible = candidate.verdict == DetectionOutcome::kFound;
    bool& have_best = plausible ? have_best_plausible : have_best_rejected;
    TargetCandidate& best = plausible ? best_plausible : best_rejected;
    if (!have_best || candidate.area_m2 > best.area_m2) {
      best = candidate;
      have_best = true;
    }
  };

  // Runs of target points; a gap wider than max_gap_m between successive
  // target points ends a run.
  bool in_run = false;
  std::size_t run_first = 0;
  std::size_t run_last = 0;
  for (std::size_t i = 0; i < profile.size(); ++i) {
    if (excess[i] <= threshold_m) continue;
    if (in_run && profile[i].y_m - profile[run_last].y_m > max_gap_m) {
      consider(run_first, run_last);
      in_run = false;
    }
    if (!in_run) {
      run_first = i;
      in_run = true;
    }
    run_last = i;
  }
  if (in_run) consider(run_first, run_last);

  if (have_best_plausible) {
    detection.outcome = DetectionOutcome::kFound;
    detection.target = best_plausible;
  } else if (have_best_rejected) {
    detection.outcome = best_rejected.verdict;
    detection.target = best_rejected;
  } else {
    detection.outcome = DetectionOutcome::kNoCandidate;
  }
  return detection;
}

}  // namespace rowguide
