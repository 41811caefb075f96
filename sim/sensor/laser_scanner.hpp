#pragma once
// The laser crop-row sensor: a laser displacement sensor sampling at a fixed
// rate through the polygon mirror. Each sample is one ray cast at that
// sample's own time, from the mirror's reflection point along the reflected
// beam, with the sensor pose interpolated to that time, so a scan is skewed
// by the machine's motion as in the real sensor. The samples of one face
// form one scan, handed over when the face's sweep ends; the first scan is
// the first face whose window opens after the sensor starts (t = 0).
//
// The scanner knows nothing of Bullet: it asks its rays of a RaySource.
// A sample's ray may be answered later (the world may cast it on a thread
// of its own while the machine steps); the scanner needs the answers when
// the face ends, and draws each sample's noise then, in the samples' order,
// so the results do not depend on when the answers came.

#include <Eigen/Geometry>
#include <cstdint>
#include <deque>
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
  std::int64_t face =
      0;  // mirror's running face number (the face in use at t = 0, then +1 each, no wrap)
  double t_end_s = 0;  // when the face's sweep ended and the scan is handed over [s]
  std::vector<ScanSample> samples;
};

// Casts one ray (origin and unit direction in the world frame [m]) and
// answers its first hit within max_m [m].
using RayCaster = std::function<RayAnswer(const Eigen::Vector3d& origin_W,
                                          const Eigen::Vector3d& direction_W, double max_m)>;

// Where the scanner's rays go: asked in turn, answered in turn.
class RaySource {
 public:
  virtual ~RaySource() = default;
  // Asks for a ray's first hit (origin and unit direction in the world
  // frame [m]) within max_m [m]; returns the ray's number, counting from 0
  // in the order asked.
  virtual std::int64_t ask(const Eigen::Vector3d& origin_W, const Eigen::Vector3d& direction_W,
                           double max_m) = 0;
  // The answer to ray n; answers are read in the order the rays were asked.
  virtual RayAnswer answer(std::int64_t n) = 0;
};
// The true target position relative to the sensor, +left [m], for a sensor
// pose at a time.
using TargetTruth = std::function<double(double t_s, const Eigen::Isometry3d& X_WS)>;

class LaserScanner {
 public:
  LaserScanner(const LaserParams& params, std::uint64_t seed);

  // Asks the ray of every sample whose time lies in (t0_s, t1_s], the
  // sensor pose interpolated between X_WS0 (at t0_s) and X_WS1 (at t1_s);
  // the faces whose sweep ended by t1_s join the ended faces.
  void sweep(double t0_s, double t1_s, const Eigen::Isometry3d& X_WS0,
             const Eigen::Isometry3d& X_WS1, RaySource& rays, const TargetTruth& truth);
  // The faces whose sweep ended and that are not taken yet, oldest first
  // (their samples complete only once taken).
  std::size_t endedFaces() const { return ended_.size(); }
  double endedFaceEnd_s(std::size_t i) const { return ended_[i].t_end_s; }
  // The oldest ended face, complete (waiting for its rays' answers).
  Scan takeEndedFace(RaySource& rays);

  // sweep(), then every ended face taken, oldest first.
  std::vector<Scan> advance(double t0_s, double t1_s, const Eigen::Isometry3d& X_WS0,
                            const Eigen::Isometry3d& X_WS1, RaySource& rays,
                            const TargetTruth& truth);
  // advance() with every ray cast at once by `cast`, the face in progress
  // complete as it returns.
  std::vector<Scan> advance(double t0_s, double t1_s, const Eigen::Isometry3d& X_WS0,
                            const Eigen::Isometry3d& X_WS1, const RayCaster& cast,
                            const TargetTruth& truth);
  // Completes every sample asked so far, the ended faces' and the face in
  // progress's, with their rays' answers.
  void settle(RaySource& rays);

  // The face being swept now (for rendering the scan in progress): its
  // samples complete as far as settle() or advance() with a RayCaster left
  // them (a sample not yet complete has only its time, angle and origin).
  const Scan& current() const { return current_; }
  const LaserParams& params() const { return params_; }

 private:
  LaserParams params_;
  std::size_t samples_per_face_;  // the most samples a face can take [-]
  std::mt19937_64 noise_rng_;
  std::normal_distribution<double> unit_normal_{0.0, 1.0};
  // The first face whose whole window lies after t = 0 [-]: one whose beam
  // had entered the window when the sensor started would frame only part
  // of the target, so it is neither sampled nor handed over.
  std::int64_t first_whole_face_;
  // Completes the samples asked, oldest first, up to those of `face`:
  // their range noise is drawn in the order the samples were taken, so a
  // scan does not depend on when its answers were read.
  void completeThrough(std::int64_t face, RaySource& rays);

  Scan current_;
  std::deque<Scan> ended_;  // faces ended, not yet taken (consecutive, oldest first)
  // The samples whose rays are not answered yet, in the order asked.
  struct PendingRay {
    std::int64_t ray;             // its number at the RaySource
    Eigen::Vector3d direction_W;  // unit, world frame
    std::int64_t face;            // the sample's face (in ended_ or current_)
    std::size_t sample;           // its index among the face's samples
  };
  std::deque<PendingRay> pending_;
};

}  // namespace rowsim::sensor
