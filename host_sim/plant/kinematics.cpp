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

AttitudeTrig::AttitudeTrig(double phi_rad, double theta_rad, double psi_rad)
    : sphi(std::sin(phi_rad)),
      cphi(std::cos(phi_rad)),
      sth(std::sin(theta_rad)),
      cth(std::cos(theta_rad)),
      spsi(std::sin(psi_rad)),
      cpsi(std::cos(psi_rad)) {}

Mat3 rotation_body_to_ned(const AttitudeTrig& a) {
  Mat3 r;
  r << a.cpsi * a.cth, -a.spsi * a.cphi + a.cpsi * a.sth * a.sphi,
      a.spsi * a.sphi + a.cpsi * a.cphi * a.sth,  //
      a.spsi * a.cth, a.cpsi * a.cphi + a.sphi * a.sth * a.spsi,
      -a.cpsi * a.sphi + a.sth * a.spsi * a.cphi,  //
      -a.sth, a.cth * a.sphi, a.cth * a.cphi;
  return r;
}

Mat3 rotation_body_to_ned(double phi_rad, double theta_rad, double psi_rad) {
  return rotation_body_to_ned(AttitudeTrig(phi_rad, theta_rad, psi_rad));
}

Mat3 euler_rate_transform(const AttitudeTrig& a) {
  const double tth = a.sth / a.cth;
  Mat3 t;
  t << 1.0, a.sphi * tth, a.cphi * tth,  //
      0.0, a.cphi, -a.sphi,              //
      0.0, a.sphi / a.cth, a.cphi / a.cth;
  return t;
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
