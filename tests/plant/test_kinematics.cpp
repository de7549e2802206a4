// Kinematics: rotation matrices orthonormal, J(eta) against hand-computed values, wrapping.
#include <algorithm>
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

namespace {
// Distance in units in the last place (of the larger magnitude).
double ulps(double a, double b) {
  const double scale = std::max(std::fabs(a), std::fabs(b));
  if (scale == 0.0) {
    return 0.0;
  }
  return std::fabs(a - b) / (std::nextafter(scale, 2.0 * scale + 1.0) - scale);
}
}  // namespace

TEST(Kinematics, AttitudeTrigMatchesTheLibraryToAnUlp) {
  // Within 1 ulp of std::sin/cos; near a zero (the reduction's pi/2 has 86 bits) within
  // 2^-53 absolute, which is what R, T and g see.
  double worst_ulps = 0.0, worst_abs = 0.0;
  for (int i = -100000; i <= 100000; ++i) {
    const double x = i * 2.5e-5 * std::numbers::pi;  // [-2.5 pi, 2.5 pi]
    const AttitudeTrig t(x, 0.5 * x, -x);
    const double got[] = {t.sphi, t.cphi, t.sth, t.cth, t.spsi, t.cpsi};
    const double want[] = {std::sin(x),       std::cos(x),  std::sin(0.5 * x),
                           std::cos(0.5 * x), std::sin(-x), std::cos(-x)};
    for (int k = 0; k < 6; ++k) {
      worst_abs = std::max(worst_abs, std::fabs(got[k] - want[k]));
      if (std::fabs(want[k]) > 1e-3) {
        worst_ulps = std::max(worst_ulps, ulps(got[k], want[k]));
      }
    }
  }
  CHECK(worst_ulps <= 1.0);
  CHECK(worst_abs <= 0x1p-53);
  const AttitudeTrig far(100.0, 0.0, 0.0);  // outside the fast range: the library itself
  CHECK(far.sphi == std::sin(100.0) && far.cphi == std::cos(100.0));
}

TEST(Kinematics, AttitudeTrigPlusAnIncrementEqualsTheTrigOfTheSum) {
  const AttitudeTrig base(0.3, -0.2, 3.0);
  double worst = 0.0;
  for (const double d : {0.0, 1e-9, -3e-5, 0.004, -0.02, 0.031, 0.1, -0.7}) {
    const AttitudeTrig a = base.plus(d, -d, 2.0 * d);
    const AttitudeTrig b(0.3 + d, -0.2 - d, 3.0 + 2.0 * d);
    worst = std::max({worst, std::fabs(a.sphi - b.sphi), std::fabs(a.cphi - b.cphi),
                      std::fabs(a.sth - b.sth), std::fabs(a.cth - b.cth),
                      std::fabs(a.spsi - b.spsi), std::fabs(a.cpsi - b.cpsi)});
  }
  CHECK(worst < 1e-15);
}
