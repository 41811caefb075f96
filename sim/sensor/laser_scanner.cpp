#include "sim/sensor/laser_scanner.hpp"

#include <cmath>

namespace rowsim::sensor {
namespace {

// A pose between a and b (their rotations as quaternions qa and qb), a
// fraction s of the way.
Eigen::Isometry3d interpolate(const Eigen::Isometry3d& a, const Eigen::Quaterniond& qa,
                              const Eigen::Isometry3d& b, const Eigen::Quaterniond& qb, double s) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = qa.slerp(s, qb).toRotationMatrix();
  out.translation() = (1.0 - s) * a.translation() + s * b.translation();
  return out;
}

}  // namespace

LaserScanner::LaserScanner(const LaserParams& params, std::uint64_t seed)
    : params_(params), noise_rng_(seed) {
  current_.face = faceAt(params_.mirror, 0.0);
  current_.t_end_s = faceEnd_s(params_.mirror, current_.face);
}

std::vector<Scan> LaserScanner::advance(double t0_s, double t1_s, const Eigen::Isometry3d& X_WS0,
                                        const Eigen::Isometry3d& X_WS1, const RayCaster& cast,
                                        const TargetTruth& truth) {
  std::vector<Scan> done;
  const double rate = params_.sample_rate_hz;
  // Sample i is taken at i / rate exactly, so no time error accumulates.
  const auto first = static_cast<std::int64_t>(std::floor(t0_s * rate)) + 1;
  const auto last = static_cast<std::int64_t>(std::floor(t1_s * rate));
  const double span_s = t1_s - t0_s;
  const Eigen::Quaterniond q0(X_WS0.rotation());
  const Eigen::Quaterniond q1(X_WS1.rotation());

  auto closeFacesBefore = [&](double t_s) {
    while (current_.t_end_s <= t_s) {
      done.push_back(std::move(current_));
      const std::int64_t next = done.back().face + 1;
      current_ = Scan{};
      current_.face = next;
      current_.t_end_s = faceEnd_s(params_.mirror, next);
    }
  };

  for (std::int64_t i = first; i <= last; ++i) {
    const double t_s = static_cast<double>(i) / rate;
    closeFacesBefore(t_s);
    const Beam beam = beamAt(params_.mirror, t_s);
    if (std::abs(beam.alpha_rad) > params_.half_angle_rad) continue;  // inside the housing

    const Eigen::Isometry3d X_WS =
        interpolate(X_WS0, q0, X_WS1, q1, span_s > 0 ? (t_s - t0_s) / span_s : 1.0);
    ScanSample sample;
    sample.t_s = t_s;
    sample.angle_rad = beam.alpha_rad;
    sample.origin_W = X_WS * beam.origin_S;
    const Eigen::Vector3d direction_W = X_WS.linear() * beam.direction_S;
    const double reach_m = castReach_m(params_);
    const RayAnswer answer = cast(sample.origin_W, direction_W, reach_m);
    const double noise_m = params_.range_noise_m * unit_normal_(noise_rng_);
    const double measured_m = answer.distance_m + noise_m;
    sample.valid =
        answer.hit && measured_m >= params_.range_min_m && measured_m <= params_.range_max_m;
    sample.range_m = sample.valid ? measured_m : 0.0;
    sample.hit_W = sample.origin_W + direction_W * (answer.hit ? answer.distance_m : reach_m);
    sample.truth_y_m = truth(t_s, X_WS);
    current_.samples.push_back(sample);
  }
  closeFacesBefore(t1_s);
  return done;
}

}  // namespace rowsim::sensor
