#include "sim/sensor/polygon_mirror.hpp"

#include <cmath>

#include "sim/core/units.hpp"

namespace rowsim::sensor {

double faceDuration_s(const PolygonMirrorParams& params) {
  return 2.0 * kPi / params.faces / params.speed_rad_s;
}

namespace {
double mirrorAngle_rad(const PolygonMirrorParams& params, double t_s) {
  return params.speed_rad_s * t_s + params.phase_rad;
}
}  // namespace

std::int64_t faceAt(const PolygonMirrorParams& params, double t_s) {
  return static_cast<std::int64_t>(
      std::floor(mirrorAngle_rad(params, t_s) / (2.0 * kPi / params.faces)));
}

double faceEnd_s(const PolygonMirrorParams& params, std::int64_t face) {
  return (static_cast<double>(face + 1) * 2.0 * kPi / params.faces - params.phase_rad) /
         params.speed_rad_s;
}

namespace {
// The face in use at t_s and its rotation from square [rad].
double faceAngle_rad(const PolygonMirrorParams& params, double t_s, std::int64_t face) {
  const double face_span_rad = 2.0 * kPi / params.faces;
  const double turned_rad =
      mirrorAngle_rad(params, t_s) - static_cast<double>(face) * face_span_rad;
  return turned_rad - 0.5 * face_span_rad;
}
}  // namespace

double beamAngle_rad(const PolygonMirrorParams& params, double t_s) {
  return 2.0 * faceAngle_rad(params, t_s, faceAt(params, t_s));
}

Beam beamAt(const PolygonMirrorParams& params, double t_s) {
  Beam beam;
  beam.face = faceAt(params, t_s);
  beam.face_angle_rad = faceAngle_rad(params, t_s, beam.face);
  beam.alpha_rad = 2.0 * beam.face_angle_rad;

  // Face normal: square (theta = 0) it points down and to the left at
  // 45 deg, (0, 1, -1)/sqrt2, towards the incoming beam and the ground, and
  // turns with the mirror about +x.
  const double c = std::cos(beam.face_angle_rad);
  const double s = std::sin(beam.face_angle_rad);
  const Eigen::Vector3d n0(0.0, std::sqrt(0.5), -std::sqrt(0.5));
  const Eigen::Vector3d normal(0.0, c * n0.y() - s * n0.z(), s * n0.y() + c * n0.z());

  // Mirror axis A sits where the square face's centre is the optical centre:
  // A = -inradius * n0 in S. The incident beam runs along -y through z = 0.
  const Eigen::Vector3d axis_S = -params.inradius_m * n0;
  const Eigen::Vector3d incident(0.0, -1.0, 0.0);
  // Face plane: normal . (p - axis) = inradius; incident line p = (0, y, 0).
  const double y_hit =
      axis_S.y() + (params.inradius_m - normal.z() * (0.0 - axis_S.z())) / normal.y();
  beam.origin_S = Eigen::Vector3d(0.0, y_hit, 0.0);
  beam.direction_S = incident - 2.0 * incident.dot(normal) * normal;
  return beam;
}

}  // namespace rowsim::sensor
