// One laser sample of a mirror face, in the controller's own types.
#ifndef ROWGUIDE_SAMPLE_H
#define ROWGUIDE_SAMPLE_H

namespace rowguide {

struct Sample {
  double t_s = 0.0;        // time the sample was taken (s); not used by the algorithm
  double angle_rad = 0.0;  // mirror angle alpha (rad), sensor frame: 0 down, + toward +y (left)
  double range_m = 0.0;    // measured distance L along the beam (m); meaningless when !valid
  bool valid = false;      // the sensor returned a distance within its measuring range
};

}  // namespace rowguide

#endif  // ROWGUIDE_SAMPLE_H
