// Kinematics: rotation matrices orthonormal, J(eta) against hand-computed values, wrapping.
#include <cmath>
#include <numbers>

#include "host_sim/plant/kinematics.hpp"

// CppUTest last: its leak-detection macros redefine new.
#include <CppUTest/TestHarness.h>

using namespace auv::sim;

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;

// Elementary rotations, composed independently of the code under test: R = Rz Ry Rx.
Mat3 rx(double a) {
  Mat3 m;
  m << 1, 0, 0, 0, std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a);
  return m;
}
Mat3 ry(double a) {
  Mat3 m;
  m << std::cos(a), 0, std::sin(a), 0, 1, 0, -std::sin(a), 0, std::cos(a);
  return m;
}
Mat3 rz(double a) {
  Mat3 m;
  m << std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a), 0, 0, 0, 1;
  return m;
}
}  // namespace

TEST_GROUP(Kinematics){};

TEST(Kinematics, RotationIsOrthonormalWithUnitDeterminant) {
  const double attitudes[][3] = {{0, 0, 0}, {10, -20, 30}, {-45, 60, 170}, {90, 5, -120}};
  for (const auto& a : attitudes) {
    const Mat3 r = rotation_body_to_ned(a[0] * kDeg, a[1] * kDeg, a[2] * kDeg);
    CHECK((r.transpose() * r - Mat3::Identity()).norm() < 1e-12);
    DOUBLES_EQUAL(1.0, r.determinant(), 1e-12);
  }
}

TEST(Kinematics, RotationEqualsYawPitchRollComposition) {
  const double phi = 20 * kDeg, theta = -35 * kDeg, psi = 110 * kDeg;
  const Mat3 expected = rz(psi) * ry(theta) * rx(phi);
  CHECK((rotation_body_to_ned(phi, theta, psi) - expected).norm() < 1e-12);
}

TEST(Kinematics, HeadingEastMapsSurgeToEast) {
  const Mat3 r = rotation_body_to_ned(0, 0, 90 * kDeg);
  const Vec3 v = r * Vec3(2.0, 0.0, 0.0);
  DOUBLES_EQUAL(0.0, v.x(), 1e-12);
  DOUBLES_EQUAL(2.0, v.y(), 1e-12);
  DOUBLES_EQUAL(0.0, v.z(), 1e-12);
}

TEST(Kinematics, NoseUpPitchMakesSurgeClimb) {
  // theta = +30 deg (nose up): z_dot = -u sin(theta) = -0.5 m/s per 1 m/s of surge.
  const Vec3 v = rotation_body_to_ned(0, 30 * kDeg, 0) * Vec3(1.0, 0.0, 0.0);
  DOUBLES_EQUAL(-0.5, v.z(), 1e-12);
  DOUBLES_EQUAL(std::sqrt(3.0) / 2.0, v.x(), 1e-12);
}

TEST(Kinematics, EulerRateTransformHandValues) {
  // phi = 30 deg, theta = 45 deg: T = [1, s tan, c tan; 0, c, -s; 0, s/cos, c/cos].
  const Mat3 t = euler_rate_transform(30 * kDeg, 45 * kDeg);
  const double s = 0.5, c = std::sqrt(3.0) / 2.0, sq2 = std::sqrt(2.0);
  DOUBLES_EQUAL(1.0, t(0, 0), 1e-12);
  DOUBLES_EQUAL(s * 1.0, t(0, 1), 1e-12);
  DOUBLES_EQUAL(c * 1.0, t(0, 2), 1e-12);
  DOUBLES_EQUAL(c, t(1, 1), 1e-12);
  DOUBLES_EQUAL(-s, t(1, 2), 1e-12);
  DOUBLES_EQUAL(s * sq2, t(2, 1), 1e-12);
  DOUBLES_EQUAL(c * sq2, t(2, 2), 1e-12);
}

TEST(Kinematics, JacobianIsBlockDiagonal) {
  Vec6 eta;
  eta << 1, 2, 3, 10 * kDeg, 20 * kDeg, 30 * kDeg;
  const Mat6 j = kinematics_jacobian(eta);
  CHECK((j.topRightCorner<3, 3>().norm() == 0.0));
  CHECK((j.bottomLeftCorner<3, 3>().norm() == 0.0));
  CHECK(((j.topLeftCorner<3, 3>() - rz(eta(5)) * ry(eta(4)) * rx(eta(3))).norm() < 1e-12));
}

TEST(Kinematics, WrapPiIntoHalfOpenInterval) {
  DOUBLES_EQUAL(std::numbers::pi, wrap_pi(std::numbers::pi), 1e-12);
  DOUBLES_EQUAL(std::numbers::pi, wrap_pi(-std::numbers::pi), 1e-12);
  DOUBLES_EQUAL(-0.5, wrap_pi(-0.5 + 6 * std::numbers::pi), 1e-12);
  DOUBLES_EQUAL(0.5, wrap_pi(0.5 - 4 * std::numbers::pi), 1e-12);
  DOUBLES_EQUAL(3.5 - 2 * std::numbers::pi, wrap_pi(3.5), 1e-12);
}

TEST(Kinematics, SkewMatrixIsCrossProduct) {
  const Vec3 a(1, -2, 3), b(0.5, 4, -1);
  CHECK((skew(a) * b - a.cross(b)).norm() < 1e-12);
}
