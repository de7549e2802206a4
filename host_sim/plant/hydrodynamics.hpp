// Hydrodynamic, control-surface, propulsion and cross-flow forces of the NPS AUV II
// (Healey & Lienard 1993). All take the velocity relative to the water, nu_r, and return
// forces and moments on the right-hand side of the equations of motion [N, N m].
#pragma once

#include "host_sim/plant/actuators.hpp"
#include "host_sim/plant/eigen_types.hpp"
#include "host_sim/plant/vehicle_params.hpp"

namespace auv::sim {

/// Below this relative surge speed [m/s] the propeller-wash factor is evaluated at this
/// speed: the published factor has 1/u terms, while every force it scales vanishes with u.
inline constexpr double kWashMinSpeedMps = 0.1;

/// Healey's velocity-dependent terms (lift, damping, added-mass Coriolis and Munk terms).
Vec6 velocity_forces(const VehicleParams& p, const Vec6& nu_r);

/// Fins, their propeller-wash terms and the two propellers (thrust and yaw moment from a
/// thrust difference), plus the surge drag that Healey folds into the propulsion term.
Vec6 control_forces(const VehicleParams& p, const Vec6& nu_r, const ActuatorState& act);

/// Cross-flow drag by strip theory: each strip's drag opposes its local cross-flow.
Vec6 cross_flow_drag(const VehicleParams& p, const Vec6& nu_r);

/// Thrust of one propeller [N] at `rpm`: the pair at equal rpm gives Healey's
/// 1/2 rho L^2 Cd0 (0.012 n)^2, n in rad/s; independent of the advance speed.
double propeller_thrust_n(const VehicleParams& p, double rpm);

/// Healey's propeller-wash factor epsilon for an equivalent single shaft at `rpm` and
/// relative surge speed u_r (guarded at low speed, see kWashMinSpeedMps; -1, no wash, for
/// a stopped or reversing propeller).
double propeller_wash_factor(const VehicleParams& p, double rpm, double u_r_mps);

}  // namespace auv::sim
