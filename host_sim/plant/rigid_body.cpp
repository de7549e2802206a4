// Inertia, Coriolis and restoring terms.
#include "host_sim/plant/rigid_body.hpp"

#include <cmath>

#include "host_sim/plant/kinematics.hpp"

namespace auv::sim {

Mat6 rigid_body_mass(const VehicleParams& p) {
  const double m = p.mass_kg();
  const Vec3 r_g(p.cg_m[0], p.cg_m[1], p.cg_m[2]);
  Mat3 inertia;
  inertia << p.ix_kgm2, -p.ixy_kgm2, -p.ixz_kgm2,  //
      -p.ixy_kgm2, p.iy_kgm2, -p.iyz_kgm2,         //
      -p.ixz_kgm2, -p.iyz_kgm2, p.iz_kgm2;
  Mat6 m_rb;
  m_rb.topLeftCorner<3, 3>() = m * Mat3::Identity();
  m_rb.topRightCorner<3, 3>() = -m * skew(r_g);
  m_rb.bottomLeftCorner<3, 3>() = m * skew(r_g);
  m_rb.bottomRightCorner<3, 3>() = inertia;
  return m_rb;
}

Mat6 added_mass(const VehicleParams& p) {
  const HydroDerivatives& d = p.d;
  // Prime values: force per linear acceleration scale with 1/2 rho L^3, force per angular
  // acceleration (and moment per linear) with L^4, moment per angular with L^5.
  Mat6 prime;
  prime << d.Xudot, 0, 0, 0, 0, 0,         //
      0, d.Yvdot, 0, d.Ypdot, 0, d.Yrdot,  //
      0, 0, d.Zwdot, 0, d.Zqdot, 0,        //
      0, d.Kvdot, 0, d.Kpdot, 0, d.Krdot,  //
      0, 0, d.Mwdot, 0, d.Mqdot, 0,        //
      0, d.Nvdot, 0, d.Npdot, 0, d.Nrdot;
  const double l = p.length_m;
  const double r3 = 0.5 * p.water_density_kgpm3 * l * l * l;
  Vec6 scale;
  scale << 1.0, 1.0, 1.0, l, l, l;
  return -r3 * scale.asDiagonal() * prime * scale.asDiagonal();
}

Mat6 rigid_body_coriolis(const Mat6& m_rb, const Vec6& nu) {
  const Vec3 nu1 = nu.head<3>();
  const Vec3 nu2 = nu.tail<3>();
  const Vec3 a = m_rb.topLeftCorner<3, 3>() * nu1 + m_rb.topRightCorner<3, 3>() * nu2;
  const Vec3 b = m_rb.bottomLeftCorner<3, 3>() * nu1 + m_rb.bottomRightCorner<3, 3>() * nu2;
  Mat6 c = Mat6::Zero();
  c.topRightCorner<3, 3>() = -skew(a);
  c.bottomLeftCorner<3, 3>() = -skew(a);
  c.bottomRightCorner<3, 3>() = -skew(b);
  return c;
}

RigidBodyConstants rigid_body_constants(const VehicleParams& p) {
  RigidBodyConstants k;
  const Mat6 m_rb = rigid_body_mass(p);
  k.mass_kg = p.mass_kg();
  k.cg_m = Vec3(p.cg_m[0], p.cg_m[1], p.cg_m[2]);
  k.inertia_kgm2 = m_rb.bottomRightCorner<3, 3>();
  k.net_weight_n = p.weight_n - p.buoyancy_n;
  for (int i = 0; i < 3; ++i) {
    k.weight_moment_arm_nm(i) = p.cg_m[i] * p.weight_n - p.cb_m[i] * p.buoyancy_n;
  }
  return k;
}

Vec6 restoring_forces(const VehicleParams& p, double phi_rad, double theta_rad) {
  return restoring_forces(p, AttitudeTrig(phi_rad, theta_rad, 0.0));
}

Vec6 restoring_forces(const VehicleParams& p, const AttitudeTrig& a) {
  return restoring_forces(rigid_body_constants(p), a);
}

}  // namespace auv::sim
