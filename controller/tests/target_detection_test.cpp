// Detection on synthetic faces with known answers: build_profile plus
// detect_target, as the controller runs them.
#include "target_detection.h"

#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "check.h"
#include "config.h"
#include "profile.h"
#include "synthetic_scan.h"

namespace rowguide {
namespace {

using testing::ScannerSetup;
using testing::Surface;

// The thesis's targets.
constexpr double kGrooveWidth_m = 0.060;
constexpr double kGrooveDepth_m = 0.070;
constexpr double kCanopyWidth_m = 0.100;
constexpr double kCanopyHeight_m = 0.060;

// Edges are interpolated linearly between neighbouring samples: exact on a
// straight flank, off by at most half the sample spacing where a corner
// (soil to flank, flank to bottom) or a curved canopy flank lies between the
// two samples. The centre, the mean of two edges, is then off by at most
// half the largest spacing: 2.3 mm for 100 samples over +-26 deg from 0.4 m.
double centre_tolerance_m(const ScannerSetup& setup) {
  return 0.5 * testing::largest_sample_spacing_m(setup);
}
// With 2 mm RMS range noise and 5 mm RMS soil roughness the threshold
// crossing moves by (height noise) / (flank slope): about 1 mm per edge on
// the groove's 70/30 flank, more where roughness tilts the soil line.
// Three times that RMS, plus the noise-free bound, over all offsets.
constexpr double kNoisyCentreTolerance_m = 6e-3;
// The RMS over all offsets must stay at half that: a bias that keeps every
// face inside the bound above would still show here. (The real system
// reached 5.7 mm RMS indoors.)
constexpr double kNoisyCentreRms_m = 3e-3;

constexpr double kMetresPerMm = 1e-3;

// Max and RMS of a set of errors, printed so the achieved accuracy is on record.
class ErrorStats {
 public:
  void add(double error_m) {
    max_m_ = std::max(max_m_, std::abs(error_m));
    sum_squares_m2_ += error_m * error_m;
    ++count_;
  }
  double max_m() const { return max_m_; }
  double rms_m() const { return count_ ? std::sqrt(sum_squares_m2_ / count_) : 0.0; }
  void print(const char* what) const {
    std::printf("  %s: %d faces, max %.2f mm, RMS %.2f mm\n", what, count_, max_m_ * 1e3,
                rms_m() * 1e3);
  }

 private:
  double max_m_ = 0.0;
  double sum_squares_m2_ = 0.0;
  int count_ = 0;
};

Detection detect(const std::vector<Sample>& samples, const Config& config) {
  std::vector<ProfilePoint> profile;
  build_profile(samples.data(), samples.size(), config.mount_height_m, &profile);
  return detect_target(profile, config);
}

Detection detect(const Surface& surface, const ScannerSetup& setup, const Config& config) {
  return detect(testing::scan_surface(surface, setup), config);
}

ScannerSetup at_height(double height_m) {
  ScannerSetup setup;
  setup.height_m = height_m;
  return setup;
}

// Offsets -150..+150 mm in 12.5 mm steps, shifted by 0.37 mm so that the
// targets do not sit symmetrically between samples.
std::vector<double> groove_offsets_m() {
  std::vector<double> offsets;
  for (int i = -12; i <= 12; ++i) offsets.push_back((12.5 * i + 0.37) * kMetresPerMm);
  return offsets;
}

// The canopy is 100 mm wide: at +-100 mm its outer edge, 150 mm out, is
// still inside the swath seen from 350 mm (171 mm at soil level).
std::vector<double> canopy_offsets_m() {
  std::vector<double> offsets;
  for (int i = -8; i <= 8; ++i) offsets.push_back((12.5 * i + 0.37) * kMetresPerMm);
  return offsets;
}

void flat_soil_has_no_target(check::Checker& t) {
  for (Mode mode : {Mode::kRow, Mode::kGroove}) {
    const Detection d = detect(testing::flat_soil(), ScannerSetup{}, default_config(mode));
    CHECK(t, !d.found());
    CHECK(t, d.outcome == DetectionOutcome::kNoCandidate);
  }
}

void rough_soil_has_no_false_target(check::Checker& t) {
  constexpr double kRoughness_m = 0.005;  // harrowed soil, RMS
  constexpr int kFaces = 200;
  int false_targets = 0;
  for (Mode mode : {Mode::kRow, Mode::kGroove}) {
    for (int seed = 1; seed <= kFaces; ++seed) {
      const Surface soil = testing::rough_soil(kRoughness_m, static_cast<std::uint32_t>(seed));
      false_targets += detect(soil, ScannerSetup{}, default_config(mode)).found() ? 1 : 0;
    }
  }
  std::printf("  rough soil: %d false targets in %d faces\n", false_targets, 2 * kFaces);
  CHECK(t, false_targets == 0);
}

void groove_found_at_every_offset_and_height(check::Checker& t) {
  const Config config = default_config(Mode::kGroove);  // mount_height_m stays 0.4
  ErrorStats stats;
  for (double height_m : {0.35, 0.40, 0.45}) {
    for (double offset_m : groove_offsets_m()) {
      const Surface surface =
          testing::with_groove(testing::flat_soil(), offset_m, kGrooveWidth_m, kGrooveDepth_m);
      const Detection d = detect(surface, at_height(height_m), config);
      CHECK(t, d.found());
      CHECK_NEAR(t, d.target.centre_y_m, offset_m, centre_tolerance_m(at_height(height_m)));
      stats.add(d.target.centre_y_m - offset_m);
    }
  }
  stats.print("groove, 350/400/450 mm, offsets -150..150 mm");
}

void canopy_found_at_every_offset_and_height(check::Checker& t) {
  const Config config = default_config(Mode::kRow);
  ErrorStats stats;
  for (double height_m : {0.35, 0.40, 0.45}) {
    for (double offset_m : canopy_offsets_m()) {
      const Surface surface =
          testing::with_canopy(testing::flat_soil(), offset_m, kCanopyWidth_m, kCanopyHeight_m);
      const Detection d = detect(surface, at_height(height_m), config);
      CHECK(t, d.found());
      CHECK_NEAR(t, d.target.centre_y_m, offset_m, centre_tolerance_m(at_height(height_m)));
      stats.add(d.target.centre_y_m - offset_m);
    }
  }
  stats.print("canopy, 350/400/450 mm, offsets -100..100 mm");
}

void wide_canopies_are_found_off_centre(check::Checker& t) {
  // Canopies up to the 250 mm max_width_mm, off centre as far as their far
  // edge (at the threshold) stays 20 mm inside the swath, so that some soil
  // anchors the soil line on that side too: the soil line must not ride on
  // them even when they cover most of the profile.
  const ScannerSetup setup;
  const double threshold_m = default_config(Mode::kRow).threshold_mm * 1e-3;
  const double reach_m = (setup.height_m - threshold_m) * std::tan(setup.half_sweep_rad);
  const double at_threshold = std::sqrt(1.0 - std::pow(threshold_m / kCanopyHeight_m, 2));
  ErrorStats stats;
  for (double width_m : {0.15, 0.2, 0.25}) {
    const double edge_m =
        0.5 * width_m * at_threshold;  // half-width where it crosses the threshold
    for (int step = -5; step <= 5; ++step) {
      const double offset_m = 0.02 * step;
      constexpr double kSoilBeyondEdge_m = 0.02;  // a few samples of soil beyond the far edge
      if (std::abs(offset_m) + edge_m > reach_m - kSoilBeyondEdge_m) continue;
      const Detection d =
          detect(testing::with_canopy(testing::flat_soil(), offset_m, width_m, kCanopyHeight_m),
                 setup, default_config(Mode::kRow));
      CHECK(t, d.found());
      CHECK_NEAR(t, d.target.centre_y_m, offset_m, centre_tolerance_m(setup));
      stats.add(d.target.centre_y_m - offset_m);
    }
  }
  stats.print("canopies 150-250 mm wide, off centre");
}

void soil_estimate_absorbs_sensor_height(check::Checker& t) {
  // 50 mm higher or lower than the nominal 0.4 m moves the whole profile by
  // 50 mm, more than the 20 mm threshold: an assumed flat zero would see
  // every soil point as target.
  constexpr double kFitTolerance_m = 1e-6;  // exact geometry, no noise
  for (double height_m : {0.35, 0.45}) {
    const Detection d =
        detect(testing::flat_soil(), at_height(height_m), default_config(Mode::kRow));
    CHECK(t, d.outcome == DetectionOutcome::kNoCandidate);
    CHECK_NEAR(t, d.soil.height_at_centre_m, 0.4 - height_m, kFitTolerance_m);
    CHECK_NEAR(t, d.soil.slope, 0.0, kFitTolerance_m);
  }
}

void tilted_soil(check::Checker& t) {
  // 0.08 = 4.6 deg: 16 mm up on the left edge of the swath, 16 mm down on the
  // right, a 32 mm difference across it.
  constexpr double kSlope = 0.08;
  ErrorStats stats;
  for (double offset_m : {-0.12, -0.05, 0.0, 0.07, 0.1}) {
    const Surface groove = testing::with_groove(testing::tilted_soil(kSlope), offset_m,
                                                kGrooveWidth_m, kGrooveDepth_m);
    const Detection g = detect(groove, ScannerSetup{}, default_config(Mode::kGroove));
    CHECK(t, g.found());
    CHECK_NEAR(t, g.target.centre_y_m, offset_m, centre_tolerance_m(ScannerSetup{}));
    stats.add(g.target.centre_y_m - offset_m);

    const Surface canopy = testing::with_canopy(testing::tilted_soil(-kSlope), offset_m,
                                                kCanopyWidth_m, kCanopyHeight_m);
    const Detection c = detect(canopy, ScannerSetup{}, default_config(Mode::kRow));
    CHECK(t, c.found());
    CHECK_NEAR(t, c.target.centre_y_m, offset_m, centre_tolerance_m(ScannerSetup{}));
    stats.add(c.target.centre_y_m - offset_m);
  }
  stats.print("tilted soil (slope 0.08), groove and canopy");
}

void rolled_sensor_sees_the_groove_in_its_own_frame(check::Checker& t) {
  // A rolled scanner measures in its own, rotated frame: a point at world
  // (y, z - h) from the mirror is at y cos(roll) + (z - h) sin(roll) in it.
  // The edges lie 20 mm deep (the threshold), so that is where the centre
  // is rotated from.
  constexpr double kRoll_rad = 3.0 * testing::kDegree_rad;
  const Config config = default_config(Mode::kGroove);
  ErrorStats stats;
  for (double roll_rad : {-kRoll_rad, kRoll_rad}) {
    for (double offset_m : {-0.1, 0.0, 0.1}) {
      ScannerSetup setup;
      setup.roll_rad = roll_rad;
      const Surface surface =
          testing::with_groove(testing::flat_soil(), offset_m, kGrooveWidth_m, kGrooveDepth_m);
      const Detection d = detect(surface, setup, config);
      const double edge_height_m = -config.threshold_mm * kMetresPerMm - setup.height_m;
      const double expected_m = offset_m * std::cos(roll_rad) + edge_height_m * std::sin(roll_rad);
      CHECK(t, d.found());
      CHECK_NEAR(t, d.target.centre_y_m, expected_m, centre_tolerance_m(setup));
      stats.add(d.target.centre_y_m - expected_m);
    }
  }
  stats.print("sensor rolled +-3 deg, groove");
}

void noisy_ranges_on_rough_soil(check::Checker& t) {
  constexpr double kRangeNoise_m = 0.002;  // laser range noise, RMS
  constexpr double kRoughness_m = 0.005;   // harrowed soil, RMS
  std::mt19937 random(20240611);
  ErrorStats groove_stats;
  ErrorStats canopy_stats;
  std::uint32_t soil_seed = 1000;
  for (double height_m : {0.35, 0.40, 0.45}) {
    for (double offset_m : groove_offsets_m()) {
      const Surface soil = testing::rough_soil(kRoughness_m, ++soil_seed);
      auto samples = testing::scan_surface(
          testing::with_groove(soil, offset_m, kGrooveWidth_m, kGrooveDepth_m),
          at_height(height_m));
      testing::add_range_noise(&samples, kRangeNoise_m, &random);
      const Detection d = detect(samples, default_config(Mode::kGroove));
      CHECK(t, d.found());
      CHECK_NEAR(t, d.target.centre_y_m, offset_m, kNoisyCentreTolerance_m);
      groove_stats.add(d.target.centre_y_m - offset_m);
    }
    for (double offset_m : canopy_offsets_m()) {
      const Surface soil = testing::rough_soil(kRoughness_m, ++soil_seed);
      auto samples = testing::scan_surface(
          testing::with_canopy(soil, offset_m, kCanopyWidth_m, kCanopyHeight_m),
          at_height(height_m));
      testing::add_range_noise(&samples, kRangeNoise_m, &random);
      const Detection d = detect(samples, default_config(Mode::kRow));
      CHECK(t, d.found());
      CHECK_NEAR(t, d.target.centre_y_m, offset_m, kNoisyCentreTolerance_m);
      canopy_stats.add(d.target.centre_y_m - offset_m);
    }
  }
  groove_stats.print("groove, 2 mm range noise, 5 mm rough soil");
  canopy_stats.print("canopy, 2 mm range noise, 5 mm rough soil");
  CHECK(t, groove_stats.rms_m() <= kNoisyCentreRms_m);
  CHECK(t, canopy_stats.rms_m() <= kNoisyCentreRms_m);
}

void dropouts_inside_the_target_are_bridged(check::Checker& t) {
  // Three samples (about 11 mm) lost in the middle of the target: the points
  // either side are closer than max_gap_mm, so the target stays one.
  const ScannerSetup setup;
  for (double offset_m : {-0.08, 0.0, 0.06}) {
    auto groove = testing::scan_surface(
        testing::with_groove(testing::flat_soil(), offset_m, kGrooveWidth_m, kGrooveDepth_m),
        setup);
    const std::size_t middle = testing::sample_nearest(groove, offset_m, setup);
    testing::drop_samples(&groove, middle - 1, middle + 1);
    const Detection g = detect(groove, default_config(Mode::kGroove));
    CHECK(t, g.found());
    CHECK(t, g.candidate_count == 1);
    CHECK_NEAR(t, g.target.centre_y_m, offset_m, centre_tolerance_m(ScannerSetup{}));

    auto canopy = testing::scan_surface(
        testing::with_canopy(testing::flat_soil(), offset_m, kCanopyWidth_m, kCanopyHeight_m),
        setup);
    const std::size_t top = testing::sample_nearest(canopy, offset_m, setup);
    testing::drop_samples(&canopy, top - 1, top + 1);
    const Detection c = detect(canopy, default_config(Mode::kRow));
    CHECK(t, c.found());
    CHECK(t, c.candidate_count == 1);
    CHECK_NEAR(t, c.target.centre_y_m, offset_m, centre_tolerance_m(ScannerSetup{}));
  }
}

void leaves_either_side_of_a_missed_stem_are_one_plant(check::Checker& t) {
  // A scan line past a young plant's stem crosses its two opposite leaves,
  // each 40 mm wide, with 30 mm of bare soil between them (the stem and
  // petioles too thin for a sample): row mode bridges the gap and finds the
  // plant's centre, as the thesis's one target frame from x1 to x2 does,
  // not one leaf alone, 35 mm off.
  const ScannerSetup setup;
  constexpr double kLeafWidth_m = 0.040;
  constexpr double kLeafGap_m = 0.030;
  constexpr double kLeafHeight_m = 0.060;
  const double half_pitch_m = 0.5 * (kLeafWidth_m + kLeafGap_m);
  for (double offset_m : {-0.08, 0.0, 0.06}) {
    const Surface leaves =
        testing::with_canopy(testing::with_canopy(testing::flat_soil(), offset_m - half_pitch_m,
                                                  kLeafWidth_m, kLeafHeight_m),
                             offset_m + half_pitch_m, kLeafWidth_m, kLeafHeight_m);
    const Detection d = detect(testing::scan_surface(leaves, setup), default_config(Mode::kRow));
    CHECK(t, d.found());
    CHECK(t, d.candidate_count == 1);
    CHECK_NEAR(t, d.target.centre_y_m, offset_m, centre_tolerance_m(setup));
  }
}

void scattered_dropouts(check::Checker& t) {
  // One sample in ten lost at random: edges then fall between samples twice
  // as far apart, so twice the noise-free tolerance.
  const double dropout_tolerance_m = 2.0 * centre_tolerance_m(ScannerSetup{});
  std::mt19937 random(77);
  std::bernoulli_distribution lost(0.1);
  for (double offset_m : {-0.1, -0.03, 0.04, 0.12}) {
    auto samples = testing::scan_surface(
        testing::with_groove(testing::flat_soil(), offset_m, kGrooveWidth_m, kGrooveDepth_m),
        ScannerSetup{});
    for (std::size_t i = 0; i < samples.size(); ++i) {
      if (lost(random)) testing::drop_samples(&samples, i, i);
    }
    const Detection d = detect(samples, default_config(Mode::kGroove));
    CHECK(t, d.found());
    CHECK_NEAR(t, d.target.centre_y_m, offset_m, dropout_tolerance_m);
  }
}

void out_of_range_returns_are_ignored(check::Checker& t) {
  // From 0.68 m the groove's bottom is farther than the laser's 0.75 m:
  // those samples come back invalid, with garbage ranges.
  {
    ScannerSetup setup = at_height(0.68);
    Config config = default_config(Mode::kGroove);
    config.mount_height_m = 0.68;
    const double offset_m = 0.05;
    const auto samples = testing::scan_surface(
        testing::with_groove(testing::flat_soil(), offset_m, kGrooveWidth_m, kGrooveDepth_m),
        setup);
    std::size_t invalid = 0;
    for (const Sample& s : samples) invalid += s.valid ? 0 : 1;
    CHECK(t, invalid > 0);
    const Detection d = detect(samples, config);
    CHECK(t, d.found());
    CHECK_NEAR(t, d.target.centre_y_m, offset_m, centre_tolerance_m(setup));
  }
  // From 0.74 m only the beams within about 9 deg of vertical return; the
  // others come back invalid with range 0, which used by mistake would be a
  // spike at y = 0 right beside the canopy.
  {
    ScannerSetup setup = at_height(0.74);
    Config config = default_config(Mode::kRow);
    config.mount_height_m = 0.74;
    const double offset_m = 0.06;
    const auto samples = testing::scan_surface(
        testing::with_canopy(testing::flat_soil(), offset_m, kCanopyWidth_m, kCanopyHeight_m),
        setup);
    std::size_t invalid = 0;
    for (const Sample& s : samples) invalid += s.valid ? 0 : 1;
    CHECK(t, invalid > samples.size() / 2);
    const Detection d = detect(samples, config);
    CHECK(t, d.found());
    CHECK_NEAR(t, d.target.centre_y_m, offset_m, centre_tolerance_m(setup));
  }
}

void empty_and_starved_scans_are_not_found(check::Checker& t) {
  const Config config = default_config(Mode::kRow);
  CHECK(t, detect(std::vector<Sample>{}, config).outcome == DetectionOutcome::kNoPoints);

  auto samples = testing::scan_surface(
      testing::with_canopy(testing::flat_soil(), 0.0, kCanopyWidth_m, kCanopyHeight_m),
      ScannerSetup{});
  auto all_invalid = samples;
  testing::drop_samples(&all_invalid, 0, all_invalid.size() - 1);
  CHECK(t, detect(all_invalid, config).outcome == DetectionOutcome::kNoPoints);

  // Four valid samples cannot tell soil from target.
  auto four_left = samples;
  testing::drop_samples(&four_left, 4, four_left.size() - 1);
  CHECK(t, detect(four_left, config).outcome == DetectionOutcome::kTooFewSoilPoints);
}

void weed_beside_the_row_loses(check::Checker& t) {
  // A weed 30 mm wide and 40 mm tall beside a 100 x 60 mm canopy, its edge
  // 105 mm from the canopy's (a weed closer than max_gap_mm belongs to the
  // target's frame, as in the thesis's x1..x2), inside the window.
  constexpr double kWeedWidth_m = 0.030;
  constexpr double kWeedHeight_m = 0.040;
  constexpr double kWeedFromRow_m = 0.17;
  Config permissive = default_config(Mode::kRow);
  permissive.min_width_mm = 10.0;  // lets the weed through the width test: area must decide

  for (double row_m : {-0.04, 0.03}) {
    for (double weed_side : {-1.0, 1.0}) {
      const double weed_m = row_m + weed_side * kWeedFromRow_m;
      if (std::abs(weed_m) > 0.15) continue;  // its edge would leave the scan
      const Surface weed_only =
          testing::with_canopy(testing::flat_soil(), weed_m, kWeedWidth_m, kWeedHeight_m);
      const Surface both = testing::with_canopy(weed_only, row_m, kCanopyWidth_m, kCanopyHeight_m);

      const Detection alone = detect(weed_only, ScannerSetup{}, permissive);
      CHECK(t, alone.found());  // the weed by itself is a plausible target ...
      CHECK_NEAR(t, alone.target.centre_y_m, weed_m, centre_tolerance_m(ScannerSetup{}));

      const Detection d = detect(both, ScannerSetup{}, permissive);
      CHECK(t, d.found());  // ... but next to the row the row's area wins
      CHECK(t, d.candidate_count == 2);
      CHECK_NEAR(t, d.target.centre_y_m, row_m, centre_tolerance_m(ScannerSetup{}));

      const Detection strict = detect(both, ScannerSetup{}, default_config(Mode::kRow));
      CHECK(t, strict.found());
      CHECK_NEAR(t, strict.target.centre_y_m, row_m, centre_tolerance_m(ScannerSetup{}));
    }
  }
}

void too_wide_targets_are_not_found(check::Checker& t) {
  // A 300 mm canopy is 273 mm wide at the 25 mm threshold (> 250 mm).
  const Detection canopy =
      detect(testing::with_canopy(testing::flat_soil(), 0.0, 0.300, kCanopyHeight_m),
             ScannerSetup{}, default_config(Mode::kRow));
  CHECK(t, !canopy.found());
  CHECK(t, canopy.outcome == DetectionOutcome::kWidthImplausible);

  // One that leaves only a few soil points at the swath's ends is not found
  // either, whether it is judged too wide or the soil cannot be told apart.
  const Detection huge =
      detect(testing::with_canopy(testing::flat_soil(), 0.0, 0.380, kCanopyHeight_m),
             ScannerSetup{}, default_config(Mode::kRow));
  CHECK(t, !huge.found());

  // A 200 mm wide, 70 mm deep hollow is 143 mm wide 20 mm down (> 120 mm).
  const Detection hollow =
      detect(testing::with_groove(testing::flat_soil(), 0.0, 0.200, kGrooveDepth_m), ScannerSetup{},
             default_config(Mode::kGroove));
  CHECK(t, !hollow.found());
  CHECK(t, hollow.outcome == DetectionOutcome::kWidthImplausible);
}

void target_outside_the_window_is_not_found(check::Checker& t) {
  Config config = default_config(Mode::kGroove);
  config.window_mm = 100.0;
  const Surface surface =
      testing::with_groove(testing::flat_soil(), 0.13, kGrooveWidth_m, kGrooveDepth_m);
  const Detection d = detect(surface, ScannerSetup{}, config);
  CHECK(t, d.outcome == DetectionOutcome::kOutsideWindow);
  CHECK_NEAR(t, d.target.centre_y_m, 0.13, centre_tolerance_m(ScannerSetup{}));
}

void too_few_target_points_are_not_found(check::Checker& t) {
  // The groove has about ten samples below the threshold from 0.4 m.
  Config config = default_config(Mode::kGroove);
  config.min_points = 30;
  const Surface surface =
      testing::with_groove(testing::flat_soil(), 0.0, kGrooveWidth_m, kGrooveDepth_m);
  CHECK(t,
        detect(surface, ScannerSetup{}, config).outcome == DetectionOutcome::kTooFewTargetPoints);
}

void sweep_direction_does_not_matter(check::Checker& t) {
  // The same samples swept the other way round: the profile is sorted by y,
  // so every number comes out bit for bit the same.
  const auto samples = testing::scan_surface(
      testing::with_canopy(testing::flat_soil(), 0.037, kCanopyWidth_m, kCanopyHeight_m),
      ScannerSetup{});
  const std::vector<Sample> reversed(samples.rbegin(), samples.rend());
  const Detection forward = detect(samples, default_config(Mode::kRow));
  const Detection backward = detect(reversed, default_config(Mode::kRow));
  CHECK(t, forward.found() && backward.found());
  CHECK(t, forward.target.centre_y_m == backward.target.centre_y_m);
  CHECK(t, forward.target.area_m2 == backward.target.area_m2);
}

void area_and_width_of_the_groove(check::Checker& t) {
  // Below the 20 mm threshold the V is a triangle 60 * 50 / 70 = 42.9 mm
  // wide and 50 mm deep: area 0.5 * 42.9 * 50 = 1071 mm^2.
  const ScannerSetup setup;
  // Each edge is off by at most half a spacing.
  const double width_tolerance_m = testing::largest_sample_spacing_m(setup);
  // Trapezoids are exact on the straight flanks; the tip between two
  // samples s apart is cut by at most slope * s^2 / 4 = 2.33 * 3.7^2 / 4 =
  // 8 mm^2 (s at the swath's centre, where the groove is). And the soil line
  // keeps the flank points less than 20 mm deep: at most 8.6 / 3.7 + 1 = 3.3
  // a side, each at most 20 mm deep, among 100 points, so it sits up to
  // 1.3 mm low, which takes up to 1.3 x 43 = 57 mm^2 off the area.
  constexpr double kAreaTolerance_m2 = (8.0 + 57.0) * 1e-6;
  const double width_m = kGrooveWidth_m * 50.0 / 70.0;
  const Detection d =
      detect(testing::with_groove(testing::flat_soil(), 0.0, kGrooveWidth_m, kGrooveDepth_m), setup,
             default_config(Mode::kGroove));
  CHECK(t, d.found());
  CHECK_NEAR(t, d.target.width_m, width_m, width_tolerance_m);
  CHECK_NEAR(t, d.target.area_m2, 0.5 * width_m * 0.050, kAreaTolerance_m2);
}

void coarse_and_fine_sampling(check::Checker& t) {
  // 60 and 120 samples a face: the tolerance follows the spacing.
  ErrorStats stats;
  for (int sample_count : {60, 120}) {
    ScannerSetup setup;
    setup.sample_count = sample_count;
    for (double offset_m : {-0.1, -0.02, 0.05, 0.09}) {
      const Detection g = detect(
          testing::with_groove(testing::flat_soil(), offset_m, kGrooveWidth_m, kGrooveDepth_m),
          setup, default_config(Mode::kGroove));
      CHECK(t, g.found());
      CHECK_NEAR(t, g.target.centre_y_m, offset_m, centre_tolerance_m(setup));
      stats.add(g.target.centre_y_m - offset_m);
      const Detection c = detect(
          testing::with_canopy(testing::flat_soil(), offset_m, kCanopyWidth_m, kCanopyHeight_m),
          setup, default_config(Mode::kRow));
      CHECK(t, c.found());
      CHECK_NEAR(t, c.target.centre_y_m, offset_m, centre_tolerance_m(setup));
      stats.add(c.target.centre_y_m - offset_m);
    }
  }
  stats.print("60 and 120 samples a face, groove and canopy");
}

}  // namespace
}  // namespace rowguide

int main() {
  using namespace rowguide;
  check::Suite suite;
  suite.run("flat soil has no target", flat_soil_has_no_target);
  suite.run("rough soil has no false target", rough_soil_has_no_false_target);
  suite.run("groove found at every offset and height", groove_found_at_every_offset_and_height);
  suite.run("canopy found at every offset and height", canopy_found_at_every_offset_and_height);
  suite.run("wide canopies are found off centre", wide_canopies_are_found_off_centre);
  suite.run("soil estimate absorbs sensor height", soil_estimate_absorbs_sensor_height);
  suite.run("tilted soil", tilted_soil);
  suite.run("rolled sensor sees the groove in its own frame",
            rolled_sensor_sees_the_groove_in_its_own_frame);
  suite.run("noisy ranges on rough soil", noisy_ranges_on_rough_soil);
  suite.run("dropouts inside the target are bridged", dropouts_inside_the_target_are_bridged);
  suite.run("leaves either side of a missed stem are one plant",
            leaves_either_side_of_a_missed_stem_are_one_plant);
  suite.run("scattered dropouts", scattered_dropouts);
  suite.run("out-of-range returns are ignored", out_of_range_returns_are_ignored);
  suite.run("empty and starved scans are not found", empty_and_starved_scans_are_not_found);
  suite.run("weed beside the row loses", weed_beside_the_row_loses);
  suite.run("too wide targets are not found", too_wide_targets_are_not_found);
  suite.run("target outside the window is not found", target_outside_the_window_is_not_found);
  suite.run("too few target points are not found", too_few_target_points_are_not_found);
  suite.run("sweep direction does not matter", sweep_direction_does_not_matter);
  suite.run("area and width of the groove", area_and_width_of_the_groove);
  suite.run("coarse and fine sampling", coarse_and_fine_sampling);
  return suite.finish();
}
