// Inertia, Coriolis and restoring terms of the 6-DOF model (Fossen's handbook, ch. 3-4).
//
//   M = M_RB + M_A,   C_RB(nu) from M_RB by the skew-symmetric parametrisation,
//   g(eta): restoring forces of weight W at r_G and buoyancy B at r_B.
//
// Only C_RB enters the dynamics: Healey's velocity derivatives (Xwq, Xvr, Yr, Zq, Muq, Nr,
// ...) already contain the added-mass Coriolis and Munk terms, so adding C_A(nu_r) would
// count them twice (docs/vehicle-model.md).
#pragma once

#include "host_sim/plant/eigen_types.hpp"
#include "host_sim/plant/kinematics.hpp"
#include "host_sim/plant/vehicle_params.hpp"

namespace auv::sim {

Mat6 rigid_body_mass(const VehicleParams& p);
Mat6 added_mass(const VehicleParams& p);

/// C_RB(nu): skew-symmetric for every nu, so nu^T C_RB(nu) nu = 0.
Mat6 rigid_body_coriolis(const Mat6& m_rb, const Vec6& nu);

/// g(eta), on the left-hand side of M nu_dot + C nu + D nu + g = tau.
Vec6 restoring_forces(const VehicleParams& p, double phi_rad, double theta_rad);
Vec6 restoring_forces(const VehicleParams& p, const AttitudeTrig& a);

}  // namespace auv::sim
