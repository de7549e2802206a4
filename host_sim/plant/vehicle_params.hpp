// NPS AUV II data (Healey & Lienard 1993, as published in Fossen's MSS; see
// shared/vehicles/nps_auv2.md and docs/vehicle-model.md).
//
// Hydrodynamic derivatives are non-dimensional ("prime") values, scaled in the model by
// 1/2 rho L^k as in Fossen's handbook. Names follow the usual notation: Xqds is
// X_{q delta_s}, Xqdsn the propeller-wash ("...n") term, and so on.
#pragma once

namespace auv::sim {

struct HydroDerivatives {
  // Surge.
  double Xpp, Xqq, Xrr, Xpr, Xudot, Xwq, Xvp, Xvr, Xqds, Xrdr, Xvv, Xww, Xvdr, Xwds, Xdsds, Xdrdr,
      Xqdsn, Xwdsn, Xdsdsn;
  // Sway.
  double Ypdot, Yrdot, Ypq, Yqr, Yvdot, Yp, Yr, Yvq, Ywp, Ywr, Yv, Yvw, Ydr;
  // Heave.
  double Zqdot, Zpp, Zpr, Zrr, Zwdot, Zq, Zvp, Zvr, Zw, Zvv, Zds, Zqn, Zwn, Zdsn;
  // Roll.
  double Kpdot, Krdot, Kpq, Kqr, Kvdot, Kp, Kr, Kvq, Kwp, Kwr, Kv, Kvw, Kpn;
  // Pitch.
  double Mqdot, Mpp, Mpr, Mrr, Mwdot, Muq, Mvp, Mvr, Muw, Mvv, Mds, Mqn, Mwn, Mdsn;
  // Yaw.
  double Npdot, Nrdot, Npq, Nqr, Nvdot, Np, Nr, Nvq, Nwp, Nwr, Nv, Nvw, Ndr;
};

/// Everything the plant reads is here, and it reads it once, when a Plant is built: scale
/// fields of a copy (a Monte Carlo draw of model error) before constructing the Plant.
struct VehicleParams {
  double length_m;                      ///< L, the scaling length
  double gravity_mps2;                  ///< g
  double weight_n;                      ///< W
  double buoyancy_n;                    ///< B
  double water_density_kgpm3;           ///< rho
  double cg_m[3];                       ///< r_G in body axes from the origin (centre of buoyancy)
  double cb_m[3];                       ///< r_B
  double ix_kgm2, iy_kgm2, iz_kgm2;     ///< moments of inertia about the origin
  double ixy_kgm2, iyz_kgm2, ixz_kgm2;  ///< products of inertia (tensor uses -Ixy etc.)
  double cd_sway, cd_heave;             ///< cross-flow drag coefficients Cdy, Cdz
  double strip_height_m, strip_breadth_m;  ///< body section for the cross-flow strips
  int cross_flow_strips;                   ///< number of strips over L (midpoint rule)
  double cd0;                              ///< Healey's propulsion drag coefficient Cd0
  double prop_advance_m;                   ///< 0.012 m: steady u = prop_advance * n [rad/s]
  double prop_lateral_offset_m;            ///< |y| of each of the two propellers
  /// Multiplies that propeller's thrust, and its share of the slipstream over the fins
  /// (docs/vehicle-model.md): 1 as built, < 1 a fouled or damaged propeller, 0 no thrust
  /// (a stopped propeller is better flown by commanding 0 rpm). Must be >= 0.
  double thrust_factor_port = 1.0, thrust_factor_stbd = 1.0;
  HydroDerivatives d;

  [[nodiscard]] double mass_kg() const { return weight_n / gravity_mps2; }
};

/// The NPS AUV II as published.
VehicleParams nps_auv2();

}  // namespace auv::sim
