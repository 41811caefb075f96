// Synthetic mirror faces for the tests: beams from a scanner at a known
// height are intersected with an analytic cross-section of soil and crop, so
// the right answer of every detection is known.
//
// Frame: lateral y (m) positive to the left, measured from the point on the
// soil datum straight below the mirror; heights z (m) positive up from the
// soil datum.
#ifndef ROWGUIDE_TESTS_SYNTHETIC_SCAN_H
#define ROWGUIDE_TESTS_SYNTHETIC_SCAN_H

#include <cstdint>
#include <functional>
#include <random>
#include <vector>

#include "sample.h"

namespace rowguide::testing {

// Height of the surface (m, + up from the soil datum) at lateral y (m, + left).
using Surface = std::function<double(double y_m)>;

// Surfaces never rise above this (m): the beam search starts there.
inline constexpr double kMaxSurfaceHeight_m = 0.1;
// ... nor sink below this (m): a beam that reaches it found nothing.
inline constexpr double kMinSurfaceHeight_m = -0.2;

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kDegree_rad = kPi / 180.0;

struct ScannerSetup {
  double height_m = 0.4;  // true mirror height above the soil datum (m)
  // Roll of the scanner about the travel axis (rad): a beam with encoder
  // angle alpha travels at alpha + roll_rad in the world, + toward the left.
  double roll_rad = 0.0;
  int sample_count = 100;                       // samples per face
  double half_sweep_rad = 26.0 * kDegree_rad;   // encoder angles rise from -half to +half (rad)
  double range_min_m = 0.25;                    // laser measuring range (m): nearer ...
  double range_max_m = 0.75;                    // ... or farther returns are flagged invalid
  double face_start_s = 0.0;                    // time of the face's first sample (s)
  double face_duration_s = 60.0 / 140.0 / 6.0;  // one face at 140 rpm, 6 faces (s)
};

// The range a sample reports when the sensor flags it invalid: garbage that
// a controller using it anyway would turn into a spike at the mirror.
inline constexpr double kInvalidRange_m = 0.0;

// One face: for each encoder angle the distance along the beam to the first
// intersection with the surface; returns outside the measuring range (or
// none) become invalid samples with range kInvalidRange_m.
std::vector<Sample> scan_surface(const Surface& surface, const ScannerSetup& setup);

// The largest distance between neighbouring beams on the soil datum (m):
// at the swath's edge, h * d(alpha) / cos^2(alpha).
double largest_sample_spacing_m(const ScannerSetup& setup);

// Adds zero-mean Gaussian noise of the given RMS (m) to the valid ranges.
void add_range_noise(std::vector<Sample>* samples, double rms_m, std::mt19937* random);

// Marks the samples first..last (inclusive) invalid, like dropouts on dark
// leaves or a clod's shadow.
void drop_samples(std::vector<Sample>* samples, std::size_t first, std::size_t last);

// The sample whose beam points closest to lateral y_m on the soil datum.
std::size_t sample_nearest(const std::vector<Sample>& samples, double y_m,
                           const ScannerSetup& setup);

Surface flat_soil();
// A plane rising toward the left: z = slope * y.
Surface tilted_soil(double slope);
// Harrowed soil: a sum of sinusoids with wavelengths 15-300 mm and random
// phases from `seed`, scaled to the given RMS height (m).
Surface rough_soil(double rms_m, std::uint32_t seed);
// A V-groove cut into `soil`: width_m wide at the top, depth_m deep at
// centre_y_m (m).
Surface with_groove(Surface soil, double centre_y_m, double width_m, double depth_m);
// A plant canopy standing on `soil`: a half ellipse width_m wide and
// height_m tall centred at centre_y_m (m).
Surface with_canopy(Surface soil, double centre_y_m, double width_m, double height_m);

}  // namespace rowguide::testing

#endif  // ROWGUIDE_TESTS_SYNTHETIC_SCAN_H
