// 6-DOF plant: equations of motion and RK4.
#include "host_sim/plant/plant.hpp"

#include <cmath>

#include "host_sim/plant/hydrodynamics.hpp"
#include "host_sim/plant/kinematics.hpp"
#include "host_sim/plant/rigid_body.hpp"

namespace auv::sim {
namespace {

// The state as one vector for RK4: nu (6), eta (6), actuators (4).
using StateVec = Eigen::Matrix<double, 16, 1>;

StateVec pack(const Vec6& nu, const Vec6& eta, const ActuatorState& a) {
  StateVec x;
  x << nu, eta, a.rudder_rad, a.stern_rad, a.rpm_port, a.rpm_stbd;
  return x;
}

PlantState unpack(const StateVec& x, double time_s) {
  PlantState s;
  s.nu = x.segment<6>(0);
  s.eta = x.segment<6>(6);
  s.act = {x(12), x(13), x(14), x(15)};
  s.time_s = time_s;
  return s;
}

}  // namespace

Vec6 relative_velocity(const PlantState& s, const Vec3& current_ned) {
  const Mat3 r = rotation_body_to_ned(s.eta(3), s.eta(4), s.eta(5));
  Vec6 nu_r = s.nu;
  nu_r.head<3>() -= r.transpose() * current_ned;
  return nu_r;
}

Plant::Plant(const PlantConfig& config)
    : config_(config),
      mass_rb_(rigid_body_mass(config.vehicle)),
      mass_a_(added_mass(config.vehicle)),
      mass_(mass_rb_ + mass_a_),
      mass_inverse_(mass_.inverse()) {}

void Plant::reset(const PlantState& state) {
  state_ = state;
  surfaced_ = state.eta(2) < 0.0;
  first_surfaced_time_s_ = surfaced_ ? state.time_s : 0.0;
}

PlantRates Plant::rates(const PlantState& s, const ActuatorCommand& saturated_cmd,
                        const Vec3& current_ned) const {
  const VehicleParams& p = config_.vehicle;
  const AttitudeTrig trig(s.eta(3), s.eta(4), s.eta(5));
  const Mat3 r = rotation_body_to_ned(trig);
  const Vec3 nu_c = r.transpose() * current_ned;
  Vec6 nu_r = s.nu;
  nu_r.head<3>() -= nu_c;

  // d/dt (R^T v_c) = -omega x (R^T v_c) for v_c constant in NED.
  Vec6 nu_c_dot = Vec6::Zero();
  nu_c_dot.head<3>() = -s.nu.tail<3>().cross(nu_c);

  const Vec6 tau = velocity_forces(p, nu_r) + control_forces(p, nu_r, s.act) +
                   cross_flow_drag(p, nu_r) - rigid_body_coriolis(mass_rb_, s.nu) * s.nu -
                   restoring_forces(p, trig) + mass_a_ * nu_c_dot;

  PlantRates out;
  out.nu_dot = mass_inverse_ * tau;
  // eta_dot = J(eta) nu, reusing R (kinematics_jacobian() would recompute it).
  out.eta_dot.head<3>() = r * s.nu.head<3>();
  out.eta_dot.tail<3>() = euler_rate_transform(trig) * s.nu.tail<3>();
  out.act_dot = actuator_rates(s.act, saturated_cmd, config_.limits);
  return out;
}

void Plant::step(const ActuatorCommand& cmd, const Vec3& current_ned) {
  const ActuatorCommand sat = saturate(cmd, config_.limits);
  const double h = config_.step_s;
  const double t = state_.time_s;
  const auto f = [&](const StateVec& x) {
    const PlantRates d = rates(unpack(x, t), sat, current_ned);
    return pack(d.nu_dot, d.eta_dot, d.act_dot);
  };
  const StateVec x0 = pack(state_.nu, state_.eta, state_.act);
  const StateVec k1 = f(x0);
  const StateVec k2 = f(x0 + 0.5 * h * k1);
  const StateVec k3 = f(x0 + 0.5 * h * k2);
  const StateVec k4 = f(x0 + h * k3);
  const StateVec x1 = x0 + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  state_ = unpack(x1, t + h);
  // Keep yaw, and roll, bounded; pitch stays within +-90 deg in any sane run.
  state_.eta(3) = wrap_pi(state_.eta(3));
  state_.eta(5) = wrap_pi(state_.eta(5));
  if (!surfaced_ && state_.eta(2) < 0.0) {
    surfaced_ = true;
    first_surfaced_time_s_ = state_.time_s;
  }
}

void Plant::advance(const ActuatorCommand& cmd, OceanCurrent& current, int steps) {
  for (int i = 0; i < steps; ++i) {
    step(cmd, current.velocity_ned());
    current.advance(config_.step_s);
  }
}

double Plant::kinetic_energy_relative_j(const PlantState& s, const Vec3& current_ned) const {
  const Vec6 nu_r = relative_velocity(s, current_ned);
  return 0.5 * nu_r.dot(mass_ * nu_r);
}

Vec3 Plant::velocity_ned(const PlantState& s) {
  return rotation_body_to_ned(s.eta(3), s.eta(4), s.eta(5)) * s.nu.head<3>();
}

bool Plant::finite() const {
  return state_.nu.allFinite() && state_.eta.allFinite() && std::isfinite(state_.act.rudder_rad) &&
         std::isfinite(state_.act.stern_rad) && std::isfinite(state_.act.rpm_port) &&
         std::isfinite(state_.act.rpm_stbd);
}

}  // namespace auv::sim
