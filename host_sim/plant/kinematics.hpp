// Euler-angle kinematics (zyx convention, Fossen): eta_dot = J(eta) nu.
//
// eta = [x y z phi theta psi] in NED [m, rad]; nu = [u v w p q r] in body [m/s, rad/s].
// J is singular at theta = +-90 deg; the vehicle never gets there in normal flight and
// the plant reports non-finite states instead of hiding them.
#pragma once

#include "host_sim/plant/eigen_types.hpp"

namespace auv::sim {

/// sin and cos of x [rad]: within 1 ulp of std::sin/cos (2^-53 absolute near their zeros),
/// at a third of glibc's cost for |x| <= 8; std::sin/cos beyond.
void sin_cos(double x_rad, double& sin_x, double& cos_x);

/// Sines and cosines of the Euler angles, computed once and shared by R, T and g.
struct AttitudeTrig {
  double sphi, cphi, sth, cth, spsi, cpsi;
  AttitudeTrig(double phi_rad, double theta_rad, double psi_rad);

  /// The same for the angles plus increments [rad], by the angle-sum identities: within a
  /// few ulp of std::sin/cos, and without a libm call for an increment below 1/32 rad (an
  /// RK4 stage's, from the step's start).
  [[nodiscard]] AttitudeTrig plus(double dphi_rad, double dtheta_rad, double dpsi_rad) const;

 private:
  AttitudeTrig() = default;
};

/// Skew-symmetric matrix S(a) with S(a) b = a x b.
Mat3 skew(const Vec3& a);

/// R(Theta): body -> NED rotation for roll phi, pitch theta, yaw psi [rad].
Mat3 rotation_body_to_ned(double phi_rad, double theta_rad, double psi_rad);
[[gnu::always_inline]] inline Mat3 rotation_body_to_ned(const AttitudeTrig& a) {
  Mat3 r;
  r << a.cpsi * a.cth, -a.spsi * a.cphi + a.cpsi * a.sth * a.sphi,
      a.spsi * a.sphi + a.cpsi * a.cphi * a.sth,  //
      a.spsi * a.cth, a.cpsi * a.cphi + a.sphi * a.sth * a.spsi,
      -a.cpsi * a.sphi + a.sth * a.spsi * a.cphi,  //
      -a.sth, a.cth * a.sphi, a.cth * a.cphi;
  return r;
}

/// T(Theta): body rates [p q r] -> Euler angle rates [phi_dot theta_dot psi_dot].
Mat3 euler_rate_transform(double phi_rad, double theta_rad);
inline Mat3 euler_rate_transform(const AttitudeTrig& a) {
  const double inv_cth = 1.0 / a.cth;
  const double tth = a.sth * inv_cth;
  Mat3 t;
  t << 1.0, a.sphi * tth, a.cphi * tth,  //
      0.0, a.cphi, -a.sphi,              //
      0.0, a.sphi * inv_cth, a.cphi * inv_cth;
  return t;
}

/// J(eta) = diag(R, T).
Mat6 kinematics_jacobian(const Vec6& eta);

/// Wraps an angle [rad] into (-pi, pi].
double wrap_pi(double angle_rad);

}  // namespace auv::sim
