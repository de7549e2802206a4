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

Mat3 rotation_body_to_ned(double phi_rad, double theta_rad, double psi_rad) {
  const double cphi = std::cos(phi_rad), sphi = std::sin(phi_rad);
  const double cth = std::cos(theta_rad), sth = std::sin(theta_rad);
  const double cpsi = std::cos(psi_rad), spsi = std::sin(psi_rad);
  Mat3 r;
  r << cpsi * cth, -spsi * cphi + cpsi * sth * sphi, spsi * sphi + cpsi * cphi * sth, spsi * cth,
      cpsi * cphi + sphi * sth * spsi, -cpsi * sphi + sth * spsi * cphi,  //
      -sth, cth * sphi, cth * cphi;
  return r;
}

Mat3 euler_rate_transform(double phi_rad, double theta_rad) {
  const double cphi = std::cos(phi_rad), sphi = std::sin(phi_rad);
  const double cth = std::cos(theta_rad), tth = std::tan(theta_rad);
  Mat3 t;
  t << 1.0, sphi * tth, cphi * tth,  //
      0.0, cphi, -sphi,              //
      0.0, sphi / cth, cphi / cth;
  return t;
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
