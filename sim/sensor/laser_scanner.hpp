#pragma once
// The laser crop-row sensor: a laser displacement sensor sampling at a fixed
// rate through the polygon mirror. Each sample is one ray cast at that
// sample's own time, from the mirror's reflection point along the reflected
// beam, with the sensor pose interpolated to that time, so a scan is skewed
// by the machine's motion as in the real sensor. The samples of one face
// form one scan, handed over when the face's sweep ends.
//
// The scanner knows nothing of Bullet: the world casts its rays through a
// callback.

#include <Eigen/Geometry>
#include <cstdint>
#include <functional>
#include <random>
#include <vector>

#include "sim/core/ray_answer.hpp"
#include "sim/sensor/polygon_mirror.hpp"

namespace rowsim::sensor {

// No defaults here: the scenario holds them (run::laserParams builds these).
struct LaserParams {
  PolygonMirrorParams mirror;
  double sample_rate_hz;  // displacement sensor sampling rate [Hz]
  double half_angle_rad;  // beam angle from vertical where the housing window ends [rad]
  double range_min_m;     // measuring range [m]
  double range_max_m;
  double range_noise_m;  // range noise std-dev [m]
};

// How far each sample's ray is cast [m]: a fifth past the measuring
// range's end, so a surface just beyond it still answers and is rejected as
// out of range, as the real sensor rejects it, rather than going unseen.
inline double castReach_m(const LaserParams& params) { return params.range_max_m * 1.2; }

struct ScanSample {
  double t_s;                // sample time [s]
  double angle_rad;          // encoder's beam angle from straight down, +left [rad]
  double range_m;            // measured distance along the beam [m] (0 when invalid)
  bool valid;                // inside the measuring range and something was hit
  Eigen::Vector3d hit_W;     // where the beam hit, world frame [m] (beam end when no hit)
  Eigen::Vector3d origin_W;  // reflection point, world frame [m]
  double truth_y_m;          // true target position relative to the sensor at t_s, +left [m]
};

struct Scan {
  std::int64_t face = 0;  // face index since t = 0
  double t_end_s = 0;     // when the face's sweep ended and the scan is handed over [s]
  std::vector<ScanSample> samples;
};

// Casts one ray (origin and unit direction in the world frame [m]) and
// answers its first hit within max_m [m].
using RayCaster = std::function<RayAnswer(const Eigen::Vector3d& origin_W,
                                          const Eigen::Vector3d& direction_W, double max_m)>;
// The true target position relative to the sensor, +left [m], for a sensor
// pose at a time.
using TargetTruth = std::function<double(double t_s, const Eigen::Isometry3d& X_WS)>;

class LaserScanner {
 public:
  LaserScanner(const LaserParams& params, std::uint64_t seed);

  // Casts every sample whose time lies in (t0_s, t1_s], the sensor pose
  // interpolated between X_WS0 (at t0_s) and X_WS1 (at t1_s). Returns the
  // scans whose faces ended by t1_s, oldest first.
  std::vector<Scan> advance(double t0_s, double t1_s, const Eigen::Isometry3d& X_WS0,
                            const Eigen::Isometry3d& X_WS1, const RayCaster& cast,
                            const TargetTruth& truth);

  // The face being swept now (for rendering the scan in progress).
  const Scan& current() const { return current_; }
  const LaserParams& params() const { return params_; }

 private:
  LaserParams params_;
  std::size_t samples_per_face_;  // the most samples a face can take [-]
  std::mt19937_64 noise_rng_;
  std::normal_distribution<double> unit_normal_{0.0, 1.0};
  Scan current_;
};

}  // namespace rowsim::sensor
