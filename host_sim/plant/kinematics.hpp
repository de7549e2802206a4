// Euler-angle kinematics (zyx convention, Fossen): eta_dot = J(eta) nu.
//
// eta = [x y z phi theta psi] in NED [m, rad]; nu = [u v w p q r] in body [m/s, rad/s].
// J is singular at theta = +-90 deg; the vehicle never gets there in normal flight and
// the plant reports non-finite states instead of hiding them.
#pragma once

#include "host_sim/plant/eigen_types.hpp"

namespace auv::sim {

/// Sines and cosines of the Euler angles, computed once and shared by R, T and g.
struct AttitudeTrig {
  double sphi, cphi, sth, cth, spsi, cpsi;
  AttitudeTrig(double phi_rad, double theta_rad, double psi_rad);
};

/// Skew-symmetric matrix S(a) with S(a) b = a x b.
Mat3 skew(const Vec3& a);

/// R(Theta): body -> NED rotation for roll phi, pitch theta, yaw psi [rad].
Mat3 rotation_body_to_ned(double phi_rad, double theta_rad, double psi_rad);
Mat3 rotation_body_to_ned(const AttitudeTrig& a);

/// T(Theta): body rates [p q r] -> Euler angle rates [phi_dot theta_dot psi_dot].
Mat3 euler_rate_transform(double phi_rad, double theta_rad);
Mat3 euler_rate_transform(const AttitudeTrig& a);

/// J(eta) = diag(R, T).
Mat6 kinematics_jacobian(const Vec6& eta);

/// Wraps an angle [rad] into (-pi, pi].
double wrap_pi(double angle_rad);

}  // namespace auv::sim
