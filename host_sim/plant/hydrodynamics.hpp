// Hydrodynamic, control-surface, propulsion and cross-flow forces of the NPS AUV II
// (Healey & Lienard 1993). All take the velocity relative to the water, nu_r, and return
// forces and moments on the right-hand side of the equations of motion [N, N m].
//
// The plant evaluates them from ScaledCoefficients, made once from VehicleParams when the
// Plant is built: every prime derivative already carries its 1/2 rho L^k. The overloads
// taking VehicleParams make the coefficients on each call (tests, one-off evaluations).
#pragma once

#include <array>

#include "host_sim/plant/actuators.hpp"
#include "host_sim/plant/eigen_types.hpp"
#include "host_sim/plant/vehicle_params.hpp"

namespace auv::sim {

/// Below this relative surge speed [m/s] the propeller-wash factor is evaluated at this
/// speed: the published factor has 1/u terms, while every force it scales vanishes with u.
inline constexpr double kWashMinSpeedMps = 0.1;

/// Most cross-flow strips a vehicle may have (VehicleParams::cross_flow_strips).
inline constexpr int kMaxCrossFlowStrips = 64;

/// The force model's coefficients in SI units: prime derivative x 1/2 rho L^k, with the
/// k of its term (docs/vehicle-model.md). Names are the derivatives'.
struct ScaledCoefficients {
  // Velocity terms (velocity_forces).
  double Xvv, Xww, Xvr, Xwq, Xvp, Xqq, Xrr, Xpr, Xpp;
  double Yv, Yvw, Yp, Yr, Yvq, Ywp, Ywr, Ypq, Yqr;
  double Zw, Zvv, Zq, Zvp, Zvr, Zpp, Zpr, Zrr;
  double Kv, Kvw, Kp, Kr, Kvq, Kwp, Kwr, Kpq, Kqr;
  double Muw, Mvv, Muq, Mvp, Mvr, Mpp, Mpr, Mrr;
  double Nv, Nvw, Np, Nr, Nvq, Nwp, Nwr, Npq, Nqr;
  // Fins and their propeller-wash terms (control_forces).
  double Xrdr, Xqds, Xvdr, Xwds, Xdsds, Xdrdr, Xqdsn, Xwdsn, Xdsdsn;
  double Ydr, Zds, Zqn, Zwn, Zdsn, Kpn, Mds, Mqn, Mwn, Mdsn, Ndr;
  // Propulsion: thrust of one propeller per rpm|rpm| [N/rpm^2] with its factor applied,
  // the factors themselves (the wash), hull drag per u|u| [N s^2/m^2], the propellers' |y|
  // [m].
  double thrust_port_n_per_rpm2, thrust_stbd_n_per_rpm2;
  double thrust_factor_port, thrust_factor_stbd;
  double hull_drag_n_per_mps2;
  double prop_lateral_offset_m;
  // Wash factor: Ct = ct_per_rpm2_mps2 n|n| / u^2 for the equivalent shaft, and
  // 1 / (sqrt(Ct1 + 1) - 1).
  double ct_per_rpm2_mps2;
  double inv_wash_ct1_term;
  // Cross-flow strips, taken two at a time (an odd count is padded with a strip of weight
  // 0 at x = 0): centres x [m, forward positive], x^2, weights; and 1/2 rho Cd (H or B) dx
  // [kg/m].
  int strip_pairs;
  alignas(16) std::array<double, kMaxCrossFlowStrips> strip_x_m;
  alignas(16) std::array<double, kMaxCrossFlowStrips> strip_x2_m2;
  alignas(16) std::array<double, kMaxCrossFlowStrips> strip_weight;
  double strip_sway_kg_per_m, strip_heave_kg_per_m;
};

ScaledCoefficients scale_coefficients(const VehicleParams& p);

/// Healey's velocity-dependent terms (lift, damping, added-mass Coriolis and Munk terms).
Vec6 velocity_forces(const ScaledCoefficients& c, const Vec6& nu_r);
Vec6 velocity_forces(const VehicleParams& p, const Vec6& nu_r);

/// Fins, their propeller-wash terms and the two propellers (thrust and yaw moment from a
/// thrust difference), plus the surge drag that Healey folds into the propulsion term.
Vec6 control_forces(const ScaledCoefficients& c, const Vec6& nu_r, const ActuatorState& act);
Vec6 control_forces(const VehicleParams& p, const Vec6& nu_r, const ActuatorState& act);

/// Cross-flow drag by strip theory: each strip's drag opposes its local cross-flow.
Vec6 cross_flow_drag(const ScaledCoefficients& c, const Vec6& nu_r);
Vec6 cross_flow_drag(const VehicleParams& p, const Vec6& nu_r);

/// velocity_forces + control_forces + cross_flow_drag, sharing the velocity products.
Vec6 hydrodynamic_forces(const ScaledCoefficients& c, const Vec6& nu_r, const ActuatorState& act);

/// Thrust of one propeller [N] at `rpm` (thrust factor 1): the pair at equal rpm gives
/// Healey's 1/2 rho L^2 Cd0 (0.012 n)^2, n in rad/s; independent of the advance speed.
double propeller_thrust_n(const VehicleParams& p, double rpm);

/// Healey's propeller-wash factor epsilon for an equivalent single shaft at `rpm` and
/// relative surge speed u_r (guarded at low speed, see kWashMinSpeedMps; -1, no wash, for
/// a stopped or reversing propeller).
double propeller_wash_factor(const VehicleParams& p, double rpm, double u_r_mps);

/// The same for the equivalent shaft's rpm|rpm| [rpm^2] (no square root needed).
double propeller_wash_factor(const ScaledCoefficients& c, double rpm_abs_rpm, double u_r_mps);

}  // namespace auv::sim
