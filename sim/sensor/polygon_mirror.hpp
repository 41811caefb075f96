#pragma once
// Geometry and timing of the polygon-mirror scanner.
//
// Sensor frame S: origin at the optical centre (the reflection point when a
// face sits square, beam straight down), x forward along travel, y left,
// z up. The mirror turns about an axis parallel to x. The displacement
// sensor's beam arrives horizontally along -y; a face turned by theta from
// square reflects it to a beam at angle alpha = 2 theta from straight down,
// positive to the left (+y). As the mirror turns the reflection point slides
// over the face, so beams do not all start at the origin: that offset is
// real and the controller, which assumes one origin, sees it as a small
// error.

#include <Eigen/Core>
#include <cstdint>

namespace rowsim::sensor {

// No defaults here: the scenario holds them (run::laserParams builds these).
struct PolygonMirrorParams {
  int faces;           // faces of the polygon [-]
  double inradius_m;   // axis-to-face distance [m]
  double speed_rad_s;  // mirror angular speed [rad/s]
  double phase_rad;    // mirror angle at t = 0 [rad]: where the motor happened to stand
};

struct Beam {
  std::int64_t face = 0;        // index of the face in use since t = 0 [-]
  double face_angle_rad = 0.0;  // face rotation from square, in [-pi/faces, pi/faces) [rad]
  double alpha_rad = 0.0;    // beam angle from straight down, +left: what the encoder reports [rad]
  Eigen::Vector3d origin_S;  // reflection point, sensor frame [m]
  Eigen::Vector3d direction_S;  // unit beam direction, sensor frame
};

// Time one face takes to pass [s]: 60 / rpm / faces.
double faceDuration_s(const PolygonMirrorParams& params);

// The face in use at t_s and the time its sweep ends [s].
std::int64_t faceAt(const PolygonMirrorParams& params, double t_s);
double faceEnd_s(const PolygonMirrorParams& params, std::int64_t face);

// The beam leaving the mirror at t_s. Mirror angle zero is the start of
// face 0; each face sweeps alpha from -2 pi/faces to +2 pi/faces.
Beam beamAt(const PolygonMirrorParams& params, double t_s);
// beamAt(params, t_s).alpha_rad alone, bit for bit, at a fraction of the
// cost (no face normal) [rad].
double beamAngle_rad(const PolygonMirrorParams& params, double t_s);

}  // namespace rowsim::sensor
