// Tests of sim/sensor/laser_scanner: the scanner over flat ground, its rays
// answered by a fake world written here (the plane z = 0), so every range,
// every sample count and every face boundary has a hand-calculated answer.

#include "sim/sensor/laser_scanner.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

#include "sim/run/part_params.hpp"
#include "sim/scenario/scenario.hpp"

namespace rowsim::sensor {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Ranges and positions from a handful of double operations on values of
// order 1 m: rounding only [m].
constexpr double kExact_m = 1e-12;
constexpr double kExact_s = 1e-12;
constexpr double kMountHeight_m = 0.4;  // sensor above the soil, as on the real implement
constexpr double kStep_s = 0.001;       // the simulator's physics step at 1 kHz

// The world of these tests: flat ground at z = 0, seen from above.
RayAnswer flatGround(const Eigen::Vector3d& origin_W, const Eigen::Vector3d& direction_W,
                     double max_m) {
  RayAnswer answer;
  if (direction_W.z() >= 0.0) return answer;
  const double distance_m = -origin_W.z() / direction_W.z();
  if (distance_m < 0.0 || distance_m > max_m) return answer;
  answer.hit = true;
  answer.distance_m = distance_m;
  return answer;
}

double noTarget(double, const Eigen::Isometry3d&) { return 0.0; }

Eigen::Isometry3d poseAt(double x_m, double y_m = 0.0) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();  // pointing down: identity rotation
  X.translation() = Eigen::Vector3d(x_m, y_m, kMountHeight_m);
  return X;
}

LaserParams noiselessLaser() {
  LaserParams p = run::laserParams(scenario::Scenario{}.sensor);
  p.mirror.faces = 6;
  p.mirror.inradius_m = 0.025;
  p.mirror.speed_rad_s = 140.0 * 2.0 * kPi / 60.0;
  p.mirror.phase_rad = 0.0;
  p.sample_rate_hz = 2000;
  p.half_angle_rad = 28.0 * kPi / 180.0;
  p.range_min_m = 0.25;
  p.range_max_m = 0.75;
  p.range_noise_m = 0.0;
  return p;
}

// Runs a standing scanner for `duration_s` in physics steps; returns the
// finished scans.
std::vector<Scan> runStanding(LaserScanner& scanner, double duration_s,
                              const RayCaster& cast = flatGround) {
  std::vector<Scan> scans;
  const auto steps = static_cast<int>(std::lround(duration_s / kStep_s));
  for (int i = 0; i < steps; ++i) {
    const double t0 = i * kStep_s;
    const double t1 = (i + 1) * kStep_s;
    for (Scan& scan : scanner.advance(t0, t1, poseAt(0.0), poseAt(0.0), cast, noTarget)) {
      scans.push_back(std::move(scan));
    }
  }
  return scans;
}

// The range a noiseless sensor reads on the plane z = 0: from the sample's
// reflection point along the beam at the encoder's angle alpha, whose
// direction (0, sin alpha, -cos alpha) meets the plane after
// z_origin / cos(alpha).
double planeRange_m(const ScanSample& s) { return s.origin_W.z() / std::cos(s.angle_rad); }

TEST(LaserScanner, SamplesPerFaceAreTheRateTimesTheTimeInTheWindow) {
  // Hand calculation: the beam is within +-half_angle while the face angle
  // is within +-half_angle / 2, i.e. for half_angle / speed seconds of each
  // face; at 2 kHz, 28 deg and 140 rpm: 2000 * 0.48869 / 14.6608 = 66.67.
  for (const double rate_hz : {1000.0, 2000.0, 5000.0}) {
    LaserParams p = noiselessLaser();
    p.sample_rate_hz = rate_hz;
    LaserScanner scanner(p, 1);
    const std::vector<Scan> scans = runStanding(scanner, 1.0);
    const double expected = rate_hz * p.half_angle_rad / p.mirror.speed_rad_s;
    ASSERT_GE(scans.size(), 13u);
    for (const Scan& scan : scans) {
      // +-1: whether a sample falls just inside or just outside at each end.
      constexpr double kOneSample = 1.0;
      EXPECT_NEAR(static_cast<double>(scan.samples.size()), expected, kOneSample)
          << "face " << scan.face << " at " << rate_hz << " Hz";
      for (const ScanSample& s : scan.samples) {
        EXPECT_LE(std::abs(s.angle_rad), p.half_angle_rad);
      }
    }
  }
}

TEST(LaserScanner, NoiselessRangesAreTheDistanceToTheGroundAlongTheBeam) {
  LaserScanner scanner(noiselessLaser(), 1);
  const std::vector<Scan> scans = runStanding(scanner, 0.5);
  ASSERT_FALSE(scans.empty());
  int checked = 0;
  for (const Scan& scan : scans) {
    for (const ScanSample& s : scan.samples) {
      ASSERT_TRUE(s.valid) << "t " << s.t_s;  // 0.40..0.45 m: inside 0.25..0.75 m
      EXPECT_NEAR(s.range_m, planeRange_m(s), kExact_m);
      // The reflection point stays on the mirror: within its 25 mm inradius
      // of the optical centre 0.4 m above the ground.
      constexpr double kOnTheMirror_m = 0.025;
      EXPECT_NEAR(s.origin_W.z(), kMountHeight_m, kOnTheMirror_m);
      EXPECT_DOUBLE_EQ(s.origin_W.x(), 0.0);
      // The hit lies on the ground, L sin(alpha) to the side of the origin.
      EXPECT_NEAR(s.hit_W.z(), 0.0, kExact_m);
      EXPECT_NEAR(s.hit_W.y(), s.origin_W.y() + s.range_m * std::sin(s.angle_rad), kExact_m);
      ++checked;
    }
  }
  EXPECT_GT(checked, 300);
}

TEST(LaserScanner, RangesOutsideTheMeasuringRangeAreInvalid) {
  // Ranges over flat ground run from 0.400 m (straight down) to about
  // 0.45 m at 28 deg; a measuring range of 0.41..0.44 m cuts off both ends.
  LaserParams p = noiselessLaser();
  p.range_min_m = 0.41;
  p.range_max_m = 0.44;
  LaserScanner scanner(p, 1);
  int valid = 0;
  int too_near = 0;
  int too_far = 0;
  for (const Scan& scan : runStanding(scanner, 0.5)) {
    for (const ScanSample& s : scan.samples) {
      const double range_m = planeRange_m(s);
      const bool inside = range_m >= p.range_min_m && range_m <= p.range_max_m;
      EXPECT_EQ(s.valid, inside) << "range " << range_m;
      if (inside) {
        EXPECT_NEAR(s.range_m, range_m, kExact_m);
        ++valid;
      } else {
        EXPECT_EQ(s.range_m, 0.0);
        ++(range_m < p.range_min_m ? too_near : too_far);
      }
    }
  }
  EXPECT_GT(valid, 0);
  EXPECT_GT(too_near, 0);
  EXPECT_GT(too_far, 0);
}

TEST(LaserScanner, RaysThatHitNothingAreInvalid) {
  LaserScanner scanner(noiselessLaser(), 1);
  const auto nothing = [](const Eigen::Vector3d&, const Eigen::Vector3d&, double) {
    return RayAnswer{};
  };
  const std::vector<Scan> scans = runStanding(scanner, 0.3, nothing);
  ASSERT_FALSE(scans.empty());
  for (const Scan& scan : scans) {
    ASSERT_FALSE(scan.samples.empty());
    for (const ScanSample& s : scan.samples) {
      EXPECT_FALSE(s.valid);
      EXPECT_EQ(s.range_m, 0.0);
    }
  }
}

TEST(LaserScanner, FacesCloseInOrderAtTheirFaceEnd) {
  // The first face handed over: at phase 0 the beam starts face 0 at -60
  // deg, before the +-28 deg window, so face 0 is swept whole; at 0.77 rad
  // it stands at 2 (0.77 - pi / 6) = 28.2 deg, past the window, so face 0
  // is not swept and face 1 comes first.
  for (const auto& [phase_rad, first_face] : {std::pair{0.0, 0}, std::pair{0.77, 1}}) {
    LaserParams p = noiselessLaser();
    p.mirror.phase_rad = phase_rad;
    LaserScanner scanner(p, 1);
    ASSERT_EQ(faceAt(p.mirror, 0.0), 0);
    std::int64_t expected_face = first_face;
    int scans_seen = 0;
    const int steps = 1000;  // 1 s: 14 faces
    for (int i = 0; i < steps; ++i) {
      const double t0 = i * kStep_s;
      const double t1 = (i + 1) * kStep_s;
      for (const Scan& scan : scanner.advance(t0, t1, poseAt(0), poseAt(0), flatGround, noTarget)) {
        EXPECT_EQ(scan.face, expected_face);
        EXPECT_NEAR(scan.t_end_s, faceEnd_s(p.mirror, scan.face), kExact_s);
        // Handed over in the step in which the face ended, not later.
        EXPECT_GT(scan.t_end_s, t0);
        EXPECT_LE(scan.t_end_s, t1);
        // Every sample belongs to the face's own sweep.
        for (const ScanSample& s : scan.samples) {
          EXPECT_LT(s.t_s, scan.t_end_s);
          EXPECT_GT(s.t_s, scan.t_end_s - faceDuration_s(p.mirror));
        }
        ++expected_face;
        ++scans_seen;
      }
    }
    // 1 s at 140 rpm: 14.0 faces; the phase shifts one boundary in or out.
    constexpr int kOneFace = 1;
    EXPECT_NEAR(scans_seen, 14, kOneFace) << "phase " << phase_rad;
    EXPECT_EQ(scanner.current().face, expected_face);
  }
}

TEST(LaserScanner, AFaceBegunBeforeTheSensorStartedIsNotHandedOver) {
  // Phase pi / 6, half a face: at t = 0 the beam points straight down, in
  // the middle of face 0's +-28 deg window. That face would frame only the
  // right half of the ground, so the first scan is face 1, swept whole:
  // its window, +-14 deg of the face's turn at 140 rpm (14.66 rad/s),
  // lasts 2 x 0.2443 / 14.66 = 33.3 ms, 66 or 67 samples at 2 kHz, from
  // -28 deg to +28 deg.
  LaserParams p = noiselessLaser();
  p.mirror.phase_rad = kPi / 6.0;
  LaserScanner scanner(p, 1);
  ASSERT_EQ(faceAt(p.mirror, 0.0), 0);
  ASSERT_NEAR(beamAngle_rad(p.mirror, 0.0), 0.0, 1e-12);
  const std::vector<Scan> scans = runStanding(scanner, 0.2);
  ASSERT_FALSE(scans.empty());
  EXPECT_EQ(scans.front().face, 1);
  const std::vector<ScanSample>& samples = scans.front().samples;
  ASSERT_GE(samples.size(), 66u);
  EXPECT_LE(samples.size(), 67u);
  const double sample_step_rad = 2.0 * p.mirror.speed_rad_s / p.sample_rate_hz;  // beam turn
  EXPECT_NEAR(samples.front().angle_rad, -p.half_angle_rad, sample_step_rad);
  EXPECT_NEAR(samples.back().angle_rad, p.half_angle_rad, sample_step_rad);
  for (const Scan& scan : scans) EXPECT_GE(scan.samples.size(), 66u) << "face " << scan.face;
}

TEST(LaserScanner, OneLongAdvanceGivesTheSameScansAsManyShortOnes) {
  // Sample times are i / rate exactly, whatever the steps: one 0.5 s call
  // and 500 calls of 1 ms produce the same samples.
  LaserScanner stepped(noiselessLaser(), 7);
  LaserScanner whole(noiselessLaser(), 7);
  const std::vector<Scan> a = runStanding(stepped, 0.5);
  const std::vector<Scan> b = whole.advance(0.0, 0.5, poseAt(0), poseAt(0), flatGround, noTarget);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].samples.size(), b[i].samples.size());
    for (std::size_t j = 0; j < a[i].samples.size(); ++j) {
      EXPECT_EQ(a[i].samples[j].t_s, b[i].samples[j].t_s);
      // The interpolated pose (a slerp between equal rotations) differs in
      // the last bits between the two step sizes.
      EXPECT_NEAR(a[i].samples[j].range_m, b[i].samples[j].range_m, kExact_m);
    }
  }
}

TEST(LaserScanner, MovingSensorPoseIsInterpolatedToEachSampleTime) {
  // The sensor moves at 1.5 m/s along x and 0.2 m/s along y; the scanner is
  // told the pose only at the ends of each step and must place each sample
  // at the pose of its own time. A square face reflects at the optical
  // centre, so the sample's origin is the sensor position plus the mirror's
  // offset along y, which does not depend on the pose's position.
  constexpr double kVx_m_s = 1.5;
  constexpr double kVy_m_s = 0.2;
  for (const double step_s : {0.001, 0.01, 0.25}) {
    LaserScanner scanner(noiselessLaser(), 1);
    int checked = 0;
    const auto steps = static_cast<int>(std::lround(0.5 / step_s));
    for (int i = 0; i < steps; ++i) {
      const double t0 = i * step_s;
      const double t1 = (i + 1) * step_s;
      const auto scans = scanner.advance(t0, t1, poseAt(kVx_m_s * t0, kVy_m_s * t0),
                                         poseAt(kVx_m_s * t1, kVy_m_s * t1), flatGround, noTarget);
      for (const Scan& scan : scans) {
        for (const ScanSample& s : scan.samples) {
          const Beam beam = beamAt(noiselessLaser().mirror, s.t_s);
          EXPECT_NEAR(s.origin_W.x(), kVx_m_s * s.t_s, kExact_m) << "step " << step_s;
          EXPECT_NEAR(s.origin_W.y(), kVy_m_s * s.t_s + beam.origin_S.y(), kExact_m);
          EXPECT_NEAR(s.origin_W.z(), kMountHeight_m + beam.origin_S.z(), kExact_m);
          ++checked;
        }
      }
    }
    EXPECT_GT(checked, 300);
  }
}

TEST(LaserScanner, ATurningSensorIsSlerpedBitForBitAsEigenDoes) {
  // The sensor rolls 0.3 rad and yaws 0.2 rad over each 2 ms step: each
  // sample's pose is Eigen's slerp between the step's ends at the sample's
  // fraction of the step, exactly (the scanner works out the angle between
  // the ends once a step).
  const auto turned = [](double roll_rad, double yaw_rad, double x_m) {
    Eigen::Isometry3d X = poseAt(x_m);
    X.linear() = (Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()) *
                  Eigen::AngleAxisd(roll_rad, Eigen::Vector3d::UnitX()))
                     .toRotationMatrix();
    return X;
  };
  constexpr double kStepTurn_s = 0.002;
  LaserScanner scanner(noiselessLaser(), 1);
  int checked = 0;
  for (int i = 0; i < 100; ++i) {
    const double t0 = i * kStepTurn_s;
    const double t1 = (i + 1) * kStepTurn_s;
    const Eigen::Isometry3d X0 = turned(0.3 * i, 0.2 * i, 0.001 * i);
    const Eigen::Isometry3d X1 = turned(0.3 * (i + 1), 0.2 * (i + 1), 0.001 * (i + 1));
    std::vector<ScanSample> samples;
    for (const Scan& scan : scanner.advance(t0, t1, X0, X1, flatGround, noTarget)) {
      samples.insert(samples.end(), scan.samples.begin(), scan.samples.end());
    }
    for (const ScanSample& s : scanner.current().samples) {
      if (s.t_s > t0 && s.t_s <= t1) samples.push_back(s);
    }
    for (const ScanSample& s : samples) {
      if (s.t_s <= t0) continue;  // a sample of an earlier step
      const double f = (s.t_s - t0) / (t1 - t0);
      Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
      X.linear() = Eigen::Quaterniond(X0.rotation())
                       .slerp(f, Eigen::Quaterniond(X1.rotation()))
                       .toRotationMatrix();
      X.translation() = (1.0 - f) * X0.translation() + f * X1.translation();
      const Beam beam = beamAt(noiselessLaser().mirror, s.t_s);
      EXPECT_EQ(s.origin_W, X * beam.origin_S) << "t = " << s.t_s;
      ++checked;
    }
  }
  EXPECT_GT(checked, 50);
}

TEST(LaserScanner, TruthIsAskedAtTheSampleTimeAndInterpolatedPose) {
  LaserScanner scanner(noiselessLaser(), 1);
  // Truth: the sensor's own x, so the interpolated pose shows through.
  const auto truth = [](double t_s, const Eigen::Isometry3d& X_WS) {
    return X_WS.translation().x() - t_s;  // zero when X_WS is the pose at t_s
  };
  const auto scans = scanner.advance(0.0, 0.3, poseAt(0.0), poseAt(0.3), flatGround, truth);
  ASSERT_FALSE(scans.empty());
  for (const Scan& scan : scans) {
    for (const ScanSample& s : scan.samples) EXPECT_NEAR(s.truth_y_m, 0.0, kExact_m);
  }
}

std::vector<double> allRanges(std::uint64_t seed, double noise_m) {
  LaserParams p = noiselessLaser();
  p.range_noise_m = noise_m;
  LaserScanner scanner(p, seed);
  std::vector<double> ranges;
  for (const Scan& scan : scanner.advance(0.0, 1.0, poseAt(0), poseAt(0), flatGround, noTarget)) {
    for (const ScanSample& s : scan.samples) ranges.push_back(s.range_m);
  }
  return ranges;
}

TEST(LaserScanner, NoiseIsSeeded) {
  const std::vector<double> a = allRanges(42, 0.001);
  EXPECT_EQ(a, allRanges(42, 0.001));
  const std::vector<double> b = allRanges(43, 0.001);
  ASSERT_EQ(a.size(), b.size());
  int differ = 0;
  for (std::size_t i = 0; i < a.size(); ++i) differ += a[i] != b[i] ? 1 : 0;
  EXPECT_EQ(differ, static_cast<int>(a.size()));
}

TEST(LaserScanner, NoiseHasTheStatedStandardDeviation) {
  // 20 s of scans give about 18,700 samples. The std-dev of a sample std-dev
  // is sigma / sqrt(2 N) = 0.5 % of sigma, that of the mean sigma / sqrt(N)
  // = 0.7 % of sigma; 5 of those is a test that fails by chance about once
  // in 2 million runs, and it is seeded, so it never fails by chance.
  constexpr double kSigma_m = 0.002;
  LaserParams p = noiselessLaser();
  p.range_noise_m = kSigma_m;
  LaserScanner scanner(p, 2024);
  double sum = 0;
  double sum_squares = 0;
  std::size_t n = 0;
  for (const Scan& scan : scanner.advance(0.0, 20.0, poseAt(0), poseAt(0), flatGround, noTarget)) {
    for (const ScanSample& s : scan.samples) {
      ASSERT_TRUE(s.valid);
      const double error_m = s.range_m - planeRange_m(s);
      sum += error_m;
      sum_squares += error_m * error_m;
      ++n;
    }
  }
  ASSERT_GT(n, 15000u);
  const double mean = sum / static_cast<double>(n);
  const double stddev = std::sqrt(sum_squares / static_cast<double>(n) - mean * mean);
  const double kMeanTolerance_m = 5.0 * kSigma_m / std::sqrt(static_cast<double>(n));
  const double kStdTolerance_m = 5.0 * kSigma_m / std::sqrt(2.0 * static_cast<double>(n));
  EXPECT_NEAR(mean, 0.0, kMeanTolerance_m);
  EXPECT_NEAR(stddev, kSigma_m, kStdTolerance_m);
}

}  // namespace
}  // namespace rowsim::sensor

namespace rowsim::sensor {
namespace {

// Answers each ray only when the scanner reads its answer, as a world
// casting on a thread of its own may, and checks the reads come in order.
class AnsweredLate : public RaySource {
 public:
  std::int64_t ask(const Eigen::Vector3d& origin_W, const Eigen::Vector3d& direction_W,
                   double max_m) override {
    asked_.push_back({origin_W, direction_W, max_m});
    return static_cast<std::int64_t>(asked_.size()) - 1;
  }
  RayAnswer answer(std::int64_t n) override {
    EXPECT_GT(n, last_read_) << "answers read out of order";
    last_read_ = n;
    const Asked& a = asked_[static_cast<std::size_t>(n)];
    return flatGround(a.origin_W, a.direction_W, a.max_m);
  }
  std::int64_t read() const { return last_read_ + 1; }

 private:
  struct Asked {
    Eigen::Vector3d origin_W, direction_W;
    double max_m;
  };
  std::vector<Asked> asked_;
  std::int64_t last_read_ = -1;
};

TEST(LaserScanner, RaysAnsweredAtTheFacesEndGiveTheSameScansNoiseAndAll) {
  // The range noise is drawn when a sample's answer is read: in the
  // samples' order whenever that is, so the scans are the same bit for bit.
  LaserParams noisy = noiselessLaser();
  noisy.range_noise_m = 0.002;
  LaserScanner at_once(noisy, 42), late(noisy, 42);
  AnsweredLate rays;
  int compared = 0;
  for (int i = 0; i < 400; ++i) {
    const double t0 = i * kStep_s, t1 = (i + 1) * kStep_s;
    const auto a =
        at_once.advance(t0, t1, poseAt(0.3 * t0), poseAt(0.3 * t1), flatGround, noTarget);
    const auto b = late.advance(t0, t1, poseAt(0.3 * t0), poseAt(0.3 * t1), rays, noTarget);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t f = 0; f < a.size(); ++f) {
      ASSERT_EQ(a[f].samples.size(), b[f].samples.size());
      for (std::size_t k = 0; k < a[f].samples.size(); ++k) {
        EXPECT_EQ(a[f].samples[k].range_m, b[f].samples[k].range_m);
        EXPECT_EQ(a[f].samples[k].valid, b[f].samples[k].valid);
        EXPECT_EQ(a[f].samples[k].hit_W, b[f].samples[k].hit_W);
        ++compared;
      }
    }
    // Halfway through a face, its rays are still unread until settle().
    if (i == 330) {  // t = 0.331 s, 63 % through face 4, in its window
      const std::int64_t before = rays.read();
      late.settle(rays);
      EXPECT_GT(rays.read(), before);
      EXPECT_EQ(late.current().samples.size(), at_once.current().samples.size());
      for (std::size_t k = 0; k < late.current().samples.size(); ++k) {
        EXPECT_EQ(late.current().samples[k].range_m, at_once.current().samples[k].range_m);
      }
    }
  }
  EXPECT_GT(compared, 200);
}

}  // namespace
}  // namespace rowsim::sensor
