#include "sim/sensor/laser_scanner.hpp"

#include <cmath>

namespace rowsim::sensor {
namespace {

// Poses between a and b: the translation linear, the rotation slerped as
// Eigen's Quaternion::slerp does, bit for bit, with the angle between the
// two rotations (the same for every sample of a step) worked out once.
class PoseInterpolation {
 public:
  PoseInterpolation(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b)
      : a_(a), b_(b), qa_(a.rotation()), qb_(b.rotation()) {
    const double one = 1.0 - Eigen::NumTraits<double>::epsilon();
    d_ = qa_.dot(qb_);
    const double abs_d = std::abs(d_);
    linear_ = abs_d >= one;
    if (!linear_) {
      theta_ = std::acos(abs_d);
      sin_theta_ = std::sin(theta_);
    }
  }

  // The pose a fraction s of the way from a to b.
  Eigen::Isometry3d at(double s) const {
    double scale0 = 1.0 - s;
    double scale1 = s;
    if (!linear_) {
      scale0 = std::sin((1.0 - s) * theta_) / sin_theta_;
      scale1 = std::sin(s * theta_) / sin_theta_;
    }
    if (d_ < 0.0) scale1 = -scale1;
    Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
    out.linear() =
        Eigen::Quaterniond(scale0 * qa_.coeffs() + scale1 * qb_.coeffs()).toRotationMatrix();
    out.translation() = (1.0 - s) * a_.translation() + s * b_.translation();
    return out;
  }

 private:
  const Eigen::Isometry3d& a_;
  const Eigen::Isometry3d& b_;
  Eigen::Quaterniond qa_, qb_;
  double d_ = 0;                      // the quaternions' dot product
  bool linear_ = false;               // so close that slerp is linear
  double theta_ = 0, sin_theta_ = 0;  // the angle between them [rad]
};

}  // namespace

LaserScanner::LaserScanner(const LaserParams& params, std::uint64_t seed)
    : params_(params),
      // A face's samples at most (the housing hides some): one buffer each.
      samples_per_face_(static_cast<std::size_t>(
                            std::ceil(params.sample_rate_hz * faceDuration_s(params.mirror))) +
                        1),
      noise_rng_(seed),
      // The face in use at t = 0 is swept whole only if its window had not
      // opened yet; otherwise the sensor starts with its next face.
      first_whole_face_(faceAt(params.mirror, 0.0) +
                        (beamAngle_rad(params.mirror, 0.0) < -params.half_angle_rad ? 0 : 1)) {
  current_.face = faceAt(params_.mirror, 0.0);
  current_.t_end_s = faceEnd_s(params_.mirror, current_.face);
  current_.samples.reserve(samples_per_face_);
}

namespace {
// Each ray cast by a function as it is asked (advance() with a RayCaster).
class CastAtOnce : public RaySource {
 public:
  explicit CastAtOnce(const RayCaster& cast) : cast_(cast) {}
  std::int64_t ask(const Eigen::Vector3d& origin_W, const Eigen::Vector3d& direction_W,
                   double max_m) override {
    answers_.push_back(cast_(origin_W, direction_W, max_m));
    return static_cast<std::int64_t>(answers_.size()) - 1;
  }
  RayAnswer answer(std::int64_t n) override { return answers_[static_cast<std::size_t>(n)]; }

 private:
  const RayCaster& cast_;
  std::vector<RayAnswer> answers_;
};
}  // namespace

std::vector<Scan> LaserScanner::advance(double t0_s, double t1_s, const Eigen::Isometry3d& X_WS0,
                                        const Eigen::Isometry3d& X_WS1, const RayCaster& cast,
                                        const TargetTruth& truth) {
  CastAtOnce rays(cast);
  std::vector<Scan> done = advance(t0_s, t1_s, X_WS0, X_WS1, rays, truth);
  settle(rays);  // the rays' numbers are this source's alone
  return done;
}

void LaserScanner::completeThrough(std::int64_t face, RaySource& rays) {
  const double reach_m = castReach_m(params_);
  while (!pending_.empty() && pending_.front().face <= face) {
    const PendingRay& pending = pending_.front();
    Scan& scan = pending.face == current_.face
                     ? current_
                     : ended_[static_cast<std::size_t>(pending.face - ended_.front().face)];
    ScanSample& sample = scan.samples[pending.sample];
    const RayAnswer answer = rays.answer(pending.ray);
    const double noise_m = params_.range_noise_m * unit_normal_(noise_rng_);
    const double measured_m = answer.distance_m + noise_m;
    sample.valid =
        answer.hit && measured_m >= params_.range_min_m && measured_m <= params_.range_max_m;
    sample.range_m = sample.valid ? measured_m : 0.0;
    sample.hit_W =
        sample.origin_W + pending.direction_W * (answer.hit ? answer.distance_m : reach_m);
    pending_.pop_front();
  }
}

void LaserScanner::settle(RaySource& rays) { completeThrough(current_.face, rays); }

Scan LaserScanner::takeEndedFace(RaySource& rays) {
  completeThrough(ended_.front().face, rays);
  Scan scan = std::move(ended_.front());
  ended_.pop_front();
  return scan;
}

std::vector<Scan> LaserScanner::advance(double t0_s, double t1_s, const Eigen::Isometry3d& X_WS0,
                                        const Eigen::Isometry3d& X_WS1, RaySource& rays,
                                        const TargetTruth& truth) {
  sweep(t0_s, t1_s, X_WS0, X_WS1, rays, truth);
  std::vector<Scan> done;
  while (!ended_.empty()) done.push_back(takeEndedFace(rays));
  return done;
}

void LaserScanner::sweep(double t0_s, double t1_s, const Eigen::Isometry3d& X_WS0,
                         const Eigen::Isometry3d& X_WS1, RaySource& rays,
                         const TargetTruth& truth) {
  const double rate = params_.sample_rate_hz;
  // Sample i is taken at i / rate exactly, so no time error accumulates.
  const auto first = static_cast<std::int64_t>(std::floor(t0_s * rate)) + 1;
  const auto last = static_cast<std::int64_t>(std::floor(t1_s * rate));
  const double span_s = t1_s - t0_s;
  const PoseInterpolation poses(X_WS0, X_WS1);
  const double reach_m = castReach_m(params_);

  auto closeFacesBefore = [&](double t_s) {
    while (current_.t_end_s <= t_s) {
      const std::int64_t next = current_.face + 1;
      if (current_.face >= first_whole_face_) ended_.push_back(std::move(current_));
      current_ = Scan{};
      current_.face = next;
      current_.t_end_s = faceEnd_s(params_.mirror, next);
      current_.samples.reserve(samples_per_face_);
    }
  };

  for (std::int64_t i = first; i <= last; ++i) {
    const double t_s = static_cast<double>(i) / rate;
    closeFacesBefore(t_s);
    if (current_.face < first_whole_face_) continue;  // a face begun before the sensor started
    if (std::abs(beamAngle_rad(params_.mirror, t_s)) > params_.half_angle_rad) {
      continue;  // inside the housing
    }
    const Beam beam = beamAt(params_.mirror, t_s);

    const Eigen::Isometry3d X_WS = poses.at(span_s > 0 ? (t_s - t0_s) / span_s : 1.0);
    ScanSample sample{};
    sample.t_s = t_s;
    sample.angle_rad = beam.alpha_rad;
    sample.origin_W = X_WS * beam.origin_S;
    const Eigen::Vector3d direction_W = X_WS.linear() * beam.direction_S;
    pending_.push_back({rays.ask(sample.origin_W, direction_W, reach_m), direction_W, current_.face,
                        current_.samples.size()});
    sample.hit_W = sample.origin_W;
    sample.truth_y_m = truth(t_s, X_WS);
    current_.samples.push_back(sample);
  }
  closeFacesBefore(t1_s);
}

}  // namespace rowsim::sensor
