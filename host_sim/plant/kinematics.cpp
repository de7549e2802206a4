// Euler-angle kinematics: rotation matrix, angle-rate transform, J(eta).
#include "host_sim/plant/kinematics.hpp"

#include <cmath>
#include <numbers>

namespace auv::sim {

Mat3 skew(const Vec3& a) {
  Mat3 s;
  s << 0.0, -a.z(), a.y(),  //
      a.z(), 0.0, -a.x(),   //
      -a.y(), a.x(), 0.0;
  return s;
}

// sin and cos of x [rad] for |x| <= 8 by reduction to [-pi/4, pi/4] (Cody-Waite, pi/2 in
// two parts, the first exact in 33 bits) and Taylor polynomials whose first omitted terms,
// r^19/19! and r^18/18!, are below 1e-18 there; within 2 ulp of std::sin/cos (test), and a
// third of glibc's instructions. Beyond 8 rad: std::sin/cos.
void sin_cos(double x, double& s, double& c) {
  constexpr double kTwoOverPi = 0.63661977236758134308;
  constexpr double kPio2Hi = 1.57079632673412561417e+00;
  constexpr double kPio2Lo = 6.07710050650619224932e-11;
  if (!(std::fabs(x) <= 8.0)) {
    s = std::sin(x);
    c = std::cos(x);
    return;
  }
  const int k = static_cast<int>(x * kTwoOverPi + (x >= 0.0 ? 0.5 : -0.5));
  const double r = (x - k * kPio2Hi) - k * kPio2Lo;
  const double z = r * r;
  const double sr =
      r + r * z *
              (-1.0 / 6.0 +
               z * (1.0 / 120.0 +
                    z * (-1.0 / 5040.0 +
                         z * (1.0 / 362880.0 + z * (-1.0 / 39916800.0 +
                                                    z * (1.0 / 6227020800.0 +
                                                         z * (-1.0 / 1307674368000.0 +
                                                              z * (1.0 / 355687428096000.0))))))));
  const double cr =
      1.0 +
      z * (-0.5 + z * (1.0 / 24.0 +
                       z * (-1.0 / 720.0 +
                            z * (1.0 / 40320.0 + z * (-1.0 / 3628800.0 +
                                                      z * (1.0 / 479001600.0 +
                                                           z * (-1.0 / 87178291200.0 +
                                                                z * (1.0 / 20922789888000.0))))))));
  switch (k & 3) {
    case 0:
      s = sr, c = cr;
      break;
    case 1:
      s = cr, c = -sr;
      break;
    case 2:
      s = -sr, c = -cr;
      break;
    default:
      s = -cr, c = sr;
      break;
  }
}

AttitudeTrig::AttitudeTrig(double phi_rad, double theta_rad, double psi_rad) {
  sin_cos(phi_rad, sphi, cphi);
  sin_cos(theta_rad, sth, cth);
  sin_cos(psi_rad, spsi, cpsi);
}

namespace {

// sin and cos of x by Taylor polynomials: for |x| <= 2^-9 (an RK4 stage's increment in
// normal flight) to x^5 and x^4, for |x| <= 1/32 to x^7 and x^8; the first omitted terms
// are below 1e-17 relative in both ranges. Beyond: the library.
void sin_cos_increment(double x, double& s, double& c) {
  const double z = x * x;
  if (std::fabs(x) <= 0x1p-9) {
    s = x + x * z * (-1.0 / 6.0 + z * (1.0 / 120.0));
    c = 1.0 + z * (-0.5 + z * (1.0 / 24.0));
    return;
  }
  if (std::fabs(x) > 1.0 / 32.0) {
    s = std::sin(x);
    c = std::cos(x);
    return;
  }
  s = x + x * z * (-1.0 / 6.0 + z * (1.0 / 120.0 + z * (-1.0 / 5040.0)));
  c = 1.0 + z * (-0.5 + z * (1.0 / 24.0 + z * (-1.0 / 720.0 + z * (1.0 / 40320.0))));
}

void rotate(double s0, double c0, double dx, double& s, double& c) {
  double sd, cd;
  sin_cos_increment(dx, sd, cd);
  s = s0 * cd + c0 * sd;
  c = c0 * cd - s0 * sd;
}

}  // namespace

AttitudeTrig AttitudeTrig::plus(double dphi_rad, double dtheta_rad, double dpsi_rad) const {
  AttitudeTrig a;
  rotate(sphi, cphi, dphi_rad, a.sphi, a.cphi);
  rotate(sth, cth, dtheta_rad, a.sth, a.cth);
  rotate(spsi, cpsi, dpsi_rad, a.spsi, a.cpsi);
  return a;
}

Mat3 rotation_body_to_ned(double phi_rad, double theta_rad, double psi_rad) {
  return rotation_body_to_ned(AttitudeTrig(phi_rad, theta_rad, psi_rad));
}

Mat3 euler_rate_transform(double phi_rad, double theta_rad) {
  return euler_rate_transform(AttitudeTrig(phi_rad, theta_rad, 0.0));
}

Mat6 kinematics_jacobian(const Vec6& eta) {
  Mat6 j = Mat6::Zero();
  j.topLeftCorner<3, 3>() = rotation_body_to_ned(eta(3), eta(4), eta(5));
  j.bottomRightCorner<3, 3>() = euler_rate_transform(eta(3), eta(4));
  return j;
}

double wrap_pi(double angle_rad) {
  constexpr double kPi = std::numbers::pi;
  double wrapped = std::fmod(angle_rad + kPi, 2.0 * kPi);
  if (wrapped <= 0.0) {
    wrapped += 2.0 * kPi;
  }
  return wrapped - kPi;
}

}  // namespace auv::sim
