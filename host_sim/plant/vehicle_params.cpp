// NPS AUV II numbers. Facts from Healey & Lienard (1993) via shared/vehicles/nps_auv2.md.
#include "host_sim/plant/vehicle_params.hpp"

namespace auv::sim {

VehicleParams nps_auv2() {
  VehicleParams p{};
  p.length_m = 5.3;
  p.gravity_mps2 = 9.81;
  p.weight_n = 53400.0;
  p.buoyancy_n = 53400.0;
  p.water_density_kgpm3 = 1025.0;
  p.cg_m[0] = 0.0;
  p.cg_m[1] = 0.0;
  p.cg_m[2] = 0.061;
  p.cb_m[0] = p.cb_m[1] = p.cb_m[2] = 0.0;
  p.ix_kgm2 = 2038.0;
  p.iy_kgm2 = 13587.0;
  p.iz_kgm2 = 13587.0;
  p.ixy_kgm2 = p.iyz_kgm2 = p.ixz_kgm2 = -13.58;
  p.cd_sway = 0.5;
  p.cd_heave = 0.6;
  p.strip_height_m = 0.53;
  p.strip_breadth_m = 0.53;
  p.cross_flow_strips = 10;
  p.cd0 = 0.00385;
  p.prop_advance_m = 0.012;
  // Not published for NPS AUV II: two shafts mounted symmetrically, just outboard of the
  // 0.53 m hull, as on the paper's vehicle (an assumption, see docs/vehicle-model.md).
  p.prop_lateral_offset_m = 0.30;

  HydroDerivatives& d = p.d;
  d.Xpp = 7.0e-3, d.Xqq = -1.5e-2, d.Xrr = 4.0e-3, d.Xpr = 7.5e-4, d.Xudot = -7.6e-3;
  d.Xwq = -2.0e-1, d.Xvp = -3.0e-3, d.Xvr = 2.0e-2, d.Xqds = 2.5e-2, d.Xrdr = -1.0e-3;
  d.Xvv = 5.3e-2, d.Xww = 1.7e-1, d.Xvdr = 1.7e-3, d.Xwds = 4.6e-2, d.Xdsds = -1.0e-2;
  d.Xdrdr = -1.0e-2, d.Xqdsn = 2.0e-3, d.Xwdsn = 3.5e-3, d.Xdsdsn = -1.6e-3;

  d.Ypdot = 1.2e-4, d.Yrdot = 1.2e-3, d.Ypq = 4.0e-3, d.Yqr = -6.5e-3, d.Yvdot = -5.5e-2;
  d.Yp = 3.0e-3, d.Yr = 3.0e-2, d.Yvq = 2.4e-2, d.Ywp = 2.3e-1, d.Ywr = -1.9e-2;
  d.Yv = -1.0e-1, d.Yvw = 6.8e-2, d.Ydr = 2.7e-2;

  d.Zqdot = -6.8e-3, d.Zpp = 1.3e-4, d.Zpr = 6.7e-3, d.Zrr = -7.4e-3, d.Zwdot = -2.4e-1;
  d.Zq = -1.4e-1, d.Zvp = -4.8e-2, d.Zvr = 4.5e-2, d.Zw = -3.0e-1, d.Zvv = -6.8e-2;
  d.Zds = -7.3e-2, d.Zqn = -2.9e-3, d.Zwn = -5.1e-3, d.Zdsn = -1.0e-2;

  d.Kpdot = -1.0e-3, d.Krdot = -3.4e-5, d.Kpq = -6.9e-5, d.Kqr = 1.7e-2, d.Kvdot = 1.2e-4;
  d.Kp = -1.1e-2, d.Kr = -8.4e-4, d.Kvq = -5.1e-3, d.Kwp = -1.3e-4, d.Kwr = 1.4e-2;
  d.Kv = 3.1e-3, d.Kvw = -1.9e-1, d.Kpn = -5.7e-4;

  d.Mqdot = -1.7e-2, d.Mpp = 5.3e-5, d.Mpr = 5.0e-3, d.Mrr = 2.9e-3, d.Mwdot = -6.8e-3;
  d.Muq = -6.8e-2, d.Mvp = 1.2e-3, d.Mvr = 1.7e-2, d.Muw = 1.0e-1, d.Mvv = -2.6e-2;
  d.Mds = -4.1e-2, d.Mqn = -1.6e-3, d.Mwn = -2.9e-3, d.Mdsn = -5.2e-3;

  d.Npdot = -3.4e-5, d.Nrdot = -3.4e-3, d.Npq = -2.1e-2, d.Nqr = 2.7e-3, d.Nvdot = 1.2e-3;
  d.Np = -8.4e-4, d.Nr = -1.6e-2, d.Nvq = -1.0e-2, d.Nwp = -1.7e-2, d.Nwr = 7.4e-3;
  d.Nv = -7.4e-3, d.Nvw = -2.7e-2, d.Ndr = -1.3e-2;
  return p;
}

}  // namespace auv::sim
