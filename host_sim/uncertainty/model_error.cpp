// Which coefficients each factor scales (the groups of docs/uncertainty.md).
#include "host_sim/uncertainty/model_error.hpp"

namespace auv::sim {

VehicleParams perturbed_vehicle(const VehicleParams& nominal, const ModelError& e,
                                const ActuatorErrors& a) {
  VehicleParams p = nominal;
  HydroDerivatives& d = p.d;
  for (double* x : {&d.Xudot, &d.Ypdot, &d.Yrdot, &d.Yvdot, &d.Zqdot, &d.Zwdot, &d.Kpdot, &d.Krdot,
                    &d.Kvdot, &d.Mqdot, &d.Mwdot, &d.Npdot, &d.Nrdot, &d.Nvdot}) {
    *x *= e.added_mass;
  }
  for (double* x : {&p.ix_kgm2, &p.iy_kgm2, &p.iz_kgm2, &p.ixy_kgm2, &p.iyz_kgm2, &p.ixz_kgm2}) {
    *x *= e.inertia;
  }
  for (double* x : {&d.Yv, &d.Yr, &d.Zw, &d.Zq, &d.Muw, &d.Muq, &d.Nv, &d.Nr, &d.Kp}) {
    *x *= e.linear_damping;
  }
  p.cd_sway *= e.cross_flow_drag;
  p.cd_heave *= e.cross_flow_drag;
  const double rudder = e.rudder * a.rudder_effectiveness;
  for (double* x : {&d.Ydr, &d.Ndr, &d.Xdrdr, &d.Xrdr, &d.Xvdr}) {
    *x *= rudder;
  }
  const double stern = e.stern_plane * a.stern_effectiveness;
  for (double* x : {&d.Zds, &d.Mds, &d.Zdsn, &d.Mdsn, &d.Xdsds, &d.Xqds, &d.Xwds, &d.Xqdsn,
                    &d.Xwdsn, &d.Xdsdsn}) {
    *x *= stern;
  }
  p.thrust_factor_port *= e.thrust * a.port_thrust;
  p.thrust_factor_stbd *= e.thrust * a.starboard_thrust;
  p.buoyancy_n += e.net_buoyancy_n;
  p.cg_m[0] += e.cg_offset_x_m;
  p.cg_m[2] += e.cg_offset_z_m;
  return p;
}

}  // namespace auv::sim
