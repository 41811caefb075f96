// Tests of sim/sensor/polygon_mirror: timing of the faces and the geometry of
// the reflected beam, checked against hand calculations and against an
// independent construction of the mirror (face plane, incident line, law of
// reflection) written here.

#include "sim/sensor/polygon_mirror.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>

#include "sim/run/part_params.hpp"
#include "sim/scenario/schema.hpp"

namespace rowsim::sensor {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

// Times and angles come out of a handful of double operations on values of
// order 1: a few hundred ulps is generous and still far below anything
// physical (1e-12 s, 1e-12 rad).
constexpr double kExact = 1e-12;
// Positions on a 25 mm mirror computed by two different routes (the code's
// closed form, the test's plane-line construction): rounding only [m].
constexpr double kGeometry_m = 1e-13;

PolygonMirrorParams mirrorAt140Rpm(double phase_rad = 0.0) {
  PolygonMirrorParams p = run::laserParams(scenario::Scenario{}.sensor).mirror;
  p.faces = 6;
  p.inradius_m = 0.025;
  p.speed_rad_s = 140.0 * 2.0 * kPi / 60.0;  // 140 rpm, exactly
  p.phase_rad = phase_rad;
  return p;
}

// The time at which face `face` has turned `fraction` (0..1) of its span.
double timeInFace(const PolygonMirrorParams& p, std::int64_t face, double fraction) {
  const double duration_s = faceDuration_s(p);
  const double start_s = faceEnd_s(p, face) - duration_s;
  return start_s + fraction * duration_s;
}

TEST(PolygonMirror, FaceDurationAt140RpmIsSixtyOver140OverSix) {
  // Thesis: at 140 rpm one of six faces takes 60 / 140 / 6 = 0.0714 s.
  EXPECT_NEAR(faceDuration_s(mirrorAt140Rpm()), 60.0 / 140.0 / 6.0, kExact);
}

TEST(PolygonMirror, FaceEndsAreOneFaceDurationApart) {
  for (const double phase_rad : {0.0, 0.3, 1.3, -2.0}) {
    const PolygonMirrorParams p = mirrorAt140Rpm(phase_rad);
    for (std::int64_t face = -3; face < 20; ++face) {
      EXPECT_NEAR(faceEnd_s(p, face) - faceEnd_s(p, face - 1), 60.0 / 140.0 / 6.0, kExact)
          << "phase " << phase_rad << " face " << face;
    }
  }
}

TEST(PolygonMirror, FaceAtAndFaceEndAgreeWithoutPhase) {
  const PolygonMirrorParams p = mirrorAt140Rpm(0.0);
  // Mirror angle zero is the start of face 0: face k runs over
  // [k T, (k + 1) T) with T = 60 / 140 / 6 s.
  const double T = 60.0 / 140.0 / 6.0;
  EXPECT_EQ(faceAt(p, 0.0), 0);
  for (std::int64_t k = 0; k < 30; ++k) {
    EXPECT_NEAR(faceEnd_s(p, k), (static_cast<double>(k) + 1.0) * T, kExact);
    EXPECT_EQ(faceAt(p, (static_cast<double>(k) + 0.001) * T), k);
    EXPECT_EQ(faceAt(p, (static_cast<double>(k) + 0.999) * T), k);
  }
}

TEST(PolygonMirror, FaceAtAndFaceEndAgreeWithPhase) {
  // Phase 1.3 rad at t = 0, face span pi/3 = 1.0472 rad: at t = 0 the mirror
  // is 0.2528 rad into face 1, which ends when it has turned another
  // 2 pi/3 - 1.3 = 0.7944 rad, i.e. at 0.7944 / 14.6608 = 0.054185 s.
  const double phase_rad = 1.3;
  const PolygonMirrorParams p = mirrorAt140Rpm(phase_rad);
  const double speed = 140.0 * 2.0 * kPi / 60.0;
  EXPECT_EQ(faceAt(p, 0.0), 1);
  EXPECT_NEAR(faceEnd_s(p, 1), (2.0 * kPi / 3.0 - phase_rad) / speed, kExact);
  // Just before and after every face end the face index steps by one.
  constexpr double kJustOff_s = 1e-9;
  for (std::int64_t face = 1; face < 30; ++face) {
    const double end_s = faceEnd_s(p, face);
    EXPECT_EQ(faceAt(p, end_s - kJustOff_s), face);
    EXPECT_EQ(faceAt(p, end_s + kJustOff_s), face + 1);
  }
  // A negative phase puts t = 0 into a negative face: -0.5 rad is in face -1.
  EXPECT_EQ(faceAt(mirrorAt140Rpm(-0.5), 0.0), -1);
}

TEST(PolygonMirror, FaceAngleSweepsTheFaceSpanAndAlphaIsTwiceIt) {
  for (const double phase_rad : {0.0, 1.3}) {
    const PolygonMirrorParams p = mirrorAt140Rpm(phase_rad);
    const double span_rad = 2.0 * kPi / 6.0;
    for (std::int64_t face = 2; face < 5; ++face) {
      for (const double fraction : {0.01, 0.25, 0.5, 0.75, 0.99}) {
        const Beam beam = beamAt(p, timeInFace(p, face, fraction));
        EXPECT_EQ(beam.face, face);
        // Hand calculation: the face has turned fraction * span from its
        // start; square (0) is mid-face.
        EXPECT_NEAR(beam.face_angle_rad, (fraction - 0.5) * span_rad, kExact);
        // Reflection doubles the turn of the mirror.
        EXPECT_NEAR(beam.alpha_rad, 2.0 * beam.face_angle_rad, kExact);
      }
    }
  }
}

TEST(PolygonMirror, BeamAngleAloneIsBeamAtsAngleBitForBit) {
  const PolygonMirrorParams p = mirrorAt140Rpm(0.37);
  for (int i = 0; i < 5000; ++i) {
    const double t_s = 0.000173 * i;
    EXPECT_EQ(beamAngle_rad(p, t_s), beamAt(p, t_s).alpha_rad) << "t = " << t_s;
  }
}

TEST(PolygonMirror, ReflectedDirectionPointsDownAtAlphaTowardsTheLeft) {
  const PolygonMirrorParams p = mirrorAt140Rpm(0.7);
  for (const double alpha_deg : {-56.0, -28.0, -10.0, 0.0, 5.0, 17.0, 28.0, 56.0}) {
    // The time at which the face angle is alpha / 2.
    const double fraction = 0.5 + 0.5 * alpha_deg * kDeg / (2.0 * kPi / 6.0);
    const Beam beam = beamAt(p, timeInFace(p, 3, fraction));
    const double alpha = alpha_deg * kDeg;
    EXPECT_NEAR(beam.alpha_rad, alpha, kExact);
    EXPECT_NEAR(beam.direction_S.x(), 0.0, kExact) << alpha_deg;
    EXPECT_NEAR(beam.direction_S.y(), std::sin(alpha), kExact) << alpha_deg;
    EXPECT_NEAR(beam.direction_S.z(), -std::cos(alpha), kExact) << alpha_deg;
  }
}

TEST(PolygonMirror, SquareFaceReflectsFromTheOpticalCentre) {
  const PolygonMirrorParams p = mirrorAt140Rpm(0.4);
  const Beam beam = beamAt(p, timeInFace(p, 7, 0.5));
  EXPECT_NEAR(beam.face_angle_rad, 0.0, kExact);
  EXPECT_NEAR(beam.origin_S.x(), 0.0, kGeometry_m);
  EXPECT_NEAR(beam.origin_S.y(), 0.0, kGeometry_m);
  EXPECT_NEAR(beam.origin_S.z(), 0.0, kGeometry_m);
  EXPECT_NEAR(beam.direction_S.z(), -1.0, kExact);
}

// An independent model of the mirror: the axis is parallel to x; square, a
// face's normal n0 points towards the incoming beam (+y) and the ground (-z)
// at 45 deg, and the face's centre is the optical centre (the origin), so
// the axis lies at -inradius * n0. A face turned by theta about +x has the
// normal R_x(theta) n0 and passes at the inradius from the axis. The
// displacement sensor's beam runs along -y on the line x = 0, z = 0.
struct MirrorModel {
  Eigen::Vector3d axis_S;
  Eigen::Vector3d normal_S;
  double inradius_m;

  MirrorModel(double inradius, double theta_rad) : inradius_m(inradius) {
    const Eigen::Vector3d n0 = Eigen::Vector3d(0.0, 1.0, -1.0).normalized();
    axis_S = -inradius * n0;
    normal_S = Eigen::AngleAxisd(theta_rad, Eigen::Vector3d::UnitX()) * n0;
  }
  // Signed distance of a point from the face plane [m].
  double distanceFromFace_m(const Eigen::Vector3d& p_S) const {
    return normal_S.dot(p_S - axis_S) - inradius_m;
  }
  Eigen::Vector3d faceCentre_S() const { return axis_S + inradius_m * normal_S; }
};

TEST(PolygonMirror, TurnedFaceReflectsWhereTheBeamMeetsItByTheLawOfReflection) {
  const PolygonMirrorParams p = mirrorAt140Rpm(2.1);
  const Eigen::Vector3d incident_S(0.0, -1.0, 0.0);
  for (const double theta_deg : {-25.0, -20.0, -15.0, -10.0, 10.0, 15.0, 20.0, 25.0}) {
    const double theta = theta_deg * kDeg;
    const double fraction = 0.5 + theta / (2.0 * kPi / 6.0);
    const Beam beam = beamAt(p, timeInFace(p, 4, fraction));
    ASSERT_NEAR(beam.face_angle_rad, theta, kExact);
    const MirrorModel mirror(p.inradius_m, theta);

    // The reflection point is on the face plane ...
    EXPECT_NEAR(mirror.distanceFromFace_m(beam.origin_S), 0.0, kGeometry_m) << theta_deg;
    // ... on the incident beam's line x = 0, z = 0 ...
    EXPECT_NEAR(beam.origin_S.x(), 0.0, kGeometry_m) << theta_deg;
    EXPECT_NEAR(beam.origin_S.z(), 0.0, kGeometry_m) << theta_deg;
    // The reflection moves away from the optical centre as the face turns:
    // a face turned by theta about an axis 25 mm behind it meets the line
    // elsewhere than at the origin (by millimetres at 10 deg).
    constexpr double kMovedOff_m = 1e-4;
    EXPECT_GT(std::abs(beam.origin_S.y()), kMovedOff_m) << theta_deg;

    // Law of reflection about the face normal: the beam is a unit vector in
    // the plane of the incident beam and the normal, and the angle of
    // incidence equals the angle of reflection.
    const Eigen::Vector3d& d = beam.direction_S;
    const Eigen::Vector3d& n = mirror.normal_S;
    EXPECT_NEAR(d.norm(), 1.0, kExact);
    EXPECT_NEAR(incident_S.cross(n).dot(d), 0.0, kExact) << theta_deg;
    const double incidence_rad = std::acos((-incident_S).dot(n));
    const double reflection_rad = std::acos(d.dot(n));
    EXPECT_NEAR(incidence_rad, reflection_rad, kExact) << theta_deg;
    // The reflected beam leaves on the normal's side of the face (it is not
    // transmitted through it) and the incident one arrives on it.
    EXPECT_GT(d.dot(n), 0.0);
    EXPECT_LT(incident_S.dot(n), 0.0);
  }
}

// Distance of the reflection point from the centre of the face in use, along
// the face, over half the face's length (inradius * tan(pi / faces)): below
// 1 the beam really comes off that face; above 1 the incident beam would
// have met the polygon elsewhere (a convex polygon is entered through one
// face only), so the computed beam does not exist.
double reachAlongFace(const PolygonMirrorParams& p, double theta_rad) {
  const double fraction = 0.5 + theta_rad / (2.0 * kPi / p.faces);
  const Beam beam = beamAt(p, timeInFace(p, 2, fraction));
  const MirrorModel mirror(p.inradius_m, beam.face_angle_rad);
  return (beam.origin_S - mirror.faceCentre_S()).norm() / (p.inradius_m * std::tan(kPi / p.faces));
}

TEST(PolygonMirror, ReflectionPointStaysOnTheFaceOverTheScannersSweep) {
  // The scanner's window (28 deg either side, scenario default) uses face
  // angles within +-14 deg; the reflection point stays on the face over
  // +-22 deg. The geometry is lopsided: the point runs off the face sooner
  // for negative face angles (beam to the right), where the face plane
  // meets the beam's line at a grazing angle.
  const PolygonMirrorParams p = mirrorAt140Rpm(0.0);
  for (double theta_deg = -22.0; theta_deg <= 22.0; theta_deg += 1.0) {
    EXPECT_LT(reachAlongFace(p, theta_deg * kDeg), 1.0) << theta_deg << " deg";
  }
  // By hand at +25 deg: the face normal at -20 deg below +y, the face centre
  // at (0.2326, 0.3651) r, so the point is 0.3651 / 0.9397 r = 0.389 r from
  // it, 0.67 of the half face; at -25 deg the normal is 70 deg below +y,
  // the centre at (-0.3651, -0.2326) r, the point 0.2326 / 0.3420 r =
  // 0.680 r from it, 1.18 of the half face: off the face. (Four-digit hand
  // arithmetic: good to 1e-3.)
  constexpr double kHandArithmetic = 1e-3;
  EXPECT_NEAR(reachAlongFace(p, 25.0 * kDeg), 0.3885 / std::tan(kPi / 6.0), kHandArithmetic);
  EXPECT_NEAR(reachAlongFace(p, -25.0 * kDeg), 0.6800 / std::tan(kPi / 6.0), kHandArithmetic);
}

TEST(PolygonMirror, LargestScanHalfAngleTheScenarioAcceptsComesOffTheFace) {
  // sensor.scan_half_angle_deg accepts up to its schema maximum; every beam
  // within that window must come off the face in use, or the scanner
  // returns ranges along beams a hexagonal mirror cannot produce.
  const scenario::KeySpec* key = scenario::findKey("sensor.scan_half_angle_deg");
  ASSERT_NE(key, nullptr);
  // Just inside the window's ends (a face angle of exactly +30 deg is the
  // next face's -30 deg).
  const double largest_face_angle_rad = 0.5 * key->max * kDeg * (1.0 - 1e-9);
  const PolygonMirrorParams p = mirrorAt140Rpm(0.0);
  EXPECT_LT(reachAlongFace(p, -largest_face_angle_rad), 1.0)
      << "sensor.scan_half_angle_deg allows " << key->max
      << " deg; beams beyond about 45 deg to the "
      << "right leave a 6-face mirror from past the face's edge";
  EXPECT_LT(reachAlongFace(p, +largest_face_angle_rad), 1.0);
}

}  // namespace
}  // namespace rowsim::sensor
