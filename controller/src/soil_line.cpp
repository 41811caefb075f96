#include "soil_line.h"

#include <algorithm>
#include <array>
#include <climits>

namespace rowguide {
namespace {

// Stage 1 tries the lines through pairs of at most this many evenly spaced
// points: 48 * 47 / 2 = 1128 lines, each scored against every point, which
// bounds the work for a fine scanner while sampling a ~0.4 m swath every
// 8 mm, finer than any target.
constexpr std::size_t kMaxConsensusPoints = 48;
// A pair must span this fraction of the profile's width, so that the
// candidate's slope is not set by two neighbouring, rough points.
constexpr double kMinPairSpanFraction = 0.25;

// A point clearly on the non-target side (beyond half the threshold) costs
// a candidate twice what a point near it earns: in row mode the soil is the
// lowest wide surface, so the top of a canopy filling two thirds of the
// swath, with all the soil below it, must lose to the soil line; yet a
// narrow furrow (a few points below the soil) costs the soil line little.
constexpr int kNonTargetSidePenalty = 2;

// The set of soil points settles after two or three refits in practice; the
// cap only guards against two sets alternating forever.
constexpr int kMaxRefits = 20;

// The line's score, or any value at most `to_beat` once the points left
// cannot lift it above `to_beat` (each point adds at most one): the caller
// keeps only a line that beats the best so far, so it picks the same line
// as with every score in full, at a fraction of the work.
int consensus_score(const std::vector<ProfilePoint>& points, const SoilLine& line, TargetSide side,
                    double threshold_m, int to_beat) {
  int score = 0;
  int left = static_cast<int>(points.size());
  for (const ProfilePoint& point : points) {
    const double excess = excess_m(point, line, side);
    if (excess < -0.5 * threshold_m) {
      score -= kNonTargetSidePenalty;
    } else if (excess <= 0.5 * threshold_m) {
      ++score;
    }
    --left;
    if (score + left <= to_beat) return score;
  }
  return score;
}

// Stage 1: the best-scoring line through two points, or nothing when no
// pair spans enough of the profile.
std::optional<SoilLine> consensus_line(const std::vector<ProfilePoint>& points, TargetSide side,
                                       double threshold_m) {
  const std::size_t count = std::min(points.size(), kMaxConsensusPoints);
  const std::size_t last = points.size() - 1;
  // points is sorted by y, so its ends give the width.
  const double min_span_m = kMinPairSpanFraction * (points[last].y_m - points[0].y_m);
  std::array<const ProfilePoint*, kMaxConsensusPoints> picked{};
  for (std::size_t i = 0; i < count; ++i) picked[i] = &points[i * last / (count - 1)];
  std::optional<SoilLine> best;
  int best_score = 0;
  for (std::size_t i = 0; i < count; ++i) {
    const ProfilePoint& a = *picked[i];
    for (std::size_t j = i + 1; j < count; ++j) {
      const ProfilePoint& b = *picked[j];
      if (b.y_m - a.y_m < min_span_m || b.y_m - a.y_m <= 0.0) continue;
      const double slope = (b.height_m - a.height_m) / (b.y_m - a.y_m);
      const SoilLine line{a.height_m - slope * a.y_m, slope};
      if (!best) {
        best = line;
        best_score = consensus_score(points, line, side, threshold_m, INT_MIN);
        continue;
      }
      const int score = consensus_score(points, line, side, threshold_m, best_score);
      if (score > best_score) {
        best = line;
        best_score = score;
      }
    }
  }
  return best;
}

// Least-squares line through the points whose mask entry is set. The slope
// is 0 when the points' lateral spread is below a micrometre, where it
// would be noise.
SoilLine least_squares(const std::vector<ProfilePoint>& points, const std::vector<char>& mask) {
  double count = 0.0, sum_y = 0.0, sum_h = 0.0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!mask[i]) continue;
    count += 1.0;
    sum_y += points[i].y_m;
    sum_h += points[i].height_m;
  }
  const double mean_y = sum_y / count;
  const double mean_h = sum_h / count;
  double s_yy = 0.0, s_yh = 0.0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!mask[i]) continue;
    const double dy = points[i].y_m - mean_y;
    s_yy += dy * dy;
    s_yh += dy * (points[i].height_m - mean_h);
  }
  constexpr double kMinSpread_m = 1e-6;
  const double slope = s_yy > count * kMinSpread_m * kMinSpread_m ? s_yh / s_yy : 0.0;
  return {mean_h - slope * mean_y, slope};
}

// Marks the points whose excess toward the target is at most threshold_m;
// returns how many.
std::size_t select_soil(const std::vector<ProfilePoint>& points, const SoilLine& soil,
                        TargetSide side, double threshold_m, std::vector<char>* mask) {
  std::size_t count = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const bool soil_point = excess_m(points[i], soil, side) <= threshold_m;
    (*mask)[i] = soil_point;
    count += soil_point ? 1 : 0;
  }
  return count;
}

}  // namespace

double excess_m(const ProfilePoint& point, const SoilLine& soil, TargetSide side) {
  const double above_m = point.height_m - soil.height_at(point.y_m);
  return side == TargetSide::kAbove ? above_m : -above_m;
}

std::optional<SoilLine> fit_soil_line(const std::vector<ProfilePoint>& points, TargetSide side,
                                      double threshold_m) {
  if (points.size() < kMinSoilPoints) return std::nullopt;
  // Without a pair wide enough (all points bunched at one y) the plain
  // least-squares line of all points is the only estimate there is.
  std::vector<char> soil_mask(points.size(), 1);
  SoilLine soil =
      consensus_line(points, side, threshold_m).value_or(least_squares(points, soil_mask));
  std::fill(soil_mask.begin(), soil_mask.end(), 0);

  std::vector<char> next_mask(points.size(), 0);
  for (int refit = 0; refit < kMaxRefits; ++refit) {
    if (select_soil(points, soil, side, threshold_m, &next_mask) < kMinSoilPoints) {
      return std::nullopt;
    }
    if (next_mask == soil_mask) break;
    soil_mask.swap(next_mask);
    soil = least_squares(points, soil_mask);
  }
  return soil;
}

}  // namespace rowguide
