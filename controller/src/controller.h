// The controller step: one mirror face in, one valve command out.
#ifndef ROWGUIDE_CONTROLLER_H
#define ROWGUIDE_CONTROLLER_H

#include <cstddef>
#include <vector>

#include "config.h"
#include "moving_average.h"
#include "profile.h"
#include "sample.h"
#include "target_detection.h"

namespace rowguide {

// What the controller commands after one face.
struct Command {
  // Valve voltage (V), + drives the implement left (+y).
  double voltage_v = 0.0;
  // Detected, unfiltered target position rel. to the sensor centre (m), sensor
  // frame, + left; 0 when not found.
  double target_y_m = 0.0;
  // A plausible target was detected in this face.
  bool target_found = false;
};

// Parameters (the Config, constant) and state (the moving-average history
// and the last voltage, changed only by step). The controller never reads a
// clock: one call is one face.
class Controller {
 public:
  // Throws std::invalid_argument with validate()'s messages when the
  // configuration is invalid.
  explicit Controller(const Config& config);

  // Profile -> detection -> moving average -> dead band and P law; on a lost
  // target, the lost_target policy (see rowguide.h). samples may be null
  // when count is 0.
  Command step(const Sample* samples, std::size_t count);

  const Config& config() const { return config_; }
  // The detection of the latest step, for diagnostics.
  const Detection& last_detection() const { return last_detection_; }

 private:
  Config config_;
  MovingAverage average_;
  double last_voltage_v_ = 0.0;  // voltage of the latest command (V), what kHold repeats
  Detection last_detection_;
  std::vector<ProfilePoint> profile_;  // reused across steps to avoid reallocating
};

}  // namespace rowguide

#endif  // ROWGUIDE_CONTROLLER_H
