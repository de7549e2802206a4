// Adaptive RBF speed controller (paper Sec. 3.1).
#include "firmware/core/control/speed_controller.hpp"

#include "firmware/core/control/law_support.hpp"
#include "firmware/core/control/nps_auv2_nominal.hpp"
#include "firmware/core/control/propeller_map.hpp"
#include "firmware/core/math.hpp"

namespace auv::core::inline AUV_CORE_VARIANT::control {

SpeedControllerConfig SpeedControllerConfig::paper() {
  SpeedControllerConfig c;
  c.surge_mass_kg = nps_auv2_nominal().surge_mass_kg;
  c.feedback_gain_per_s = R(2.5);  // k_u
  c.adaptation_gain = R(1.8);      // gamma_u
  c.leakage_s = R(1.2);            // lambda_u
  PropellerMap map;
  const Real thrust_max = map.configure(PropellerMapConfig::nps_auv2()) == ConfigError::kOk
                              ? map.max_total_thrust_n()
                              : R(0);
  c.thrust_max_n = thrust_max;
  c.thrust_min_n = -thrust_max;
  c.saturated_adaptation_scale = R(0);
  // Seven nodes over 0..3 m/s (the speed envelope up to the 3.08 m/s top speed), spacing =
  // width = 0.5 m/s: neighbours overlap at exp(-1), |Phi|^2 ~ 1.2 everywhere inside. f_u
  // is at most (55.4 * 3.1^2 + |d_u|) / m_u ~ 0.1-0.2 m/s^2: |W| <= 0.5 leaves room.
  c.network = make_grid_network<1, 7>({R(0)}, {R(3)}, {7}, {R(0.5)}, R(0.5));
  return c;
}

SpeedControllerConfig SpeedControllerConfig::tuned() {
  SpeedControllerConfig c = paper();
  // k_u = 2.5 1/s is m_u k_u = 15,000 N per m/s of measured surge: a MEMS INS's surge
  // noise alone then swung the thrust between its limits, and the ANN's speed error was
  // 2.9 times the PID's (whose proportional gain is ~2,870 N/(m/s)). 0.5 1/s is the PID's
  // gain (3,010 N/(m/s)); what the feedback no longer holds the network learns: steady
  // error e = f_u / (k_u + |Phi|^2 / lambda) with |Phi|^2 ~ 1.2, ~0.1 mm/s at lambda =
  // 0.01 s for 240 N of drag and disturbance. Gamma = 0.1 keeps the noise out of W (the
  // leak rate Gamma lambda = 0.001 1/s pulls unused weights back over minutes, within the
  // +-0.5 bound the basis leaves).
  c.feedback_gain_per_s = R(0.5);
  c.adaptation_gain = R(0.1);
  c.leakage_s = R(0.01);
  // The basis at the surge low-passed 0.5 s and the fins' drag fed forward (the header;
  // docs/autopilot.md "Speed"): the MEMS-grade spiral's speed error against the PID's
  // 1.09 -> 0.95 (median ratio, +-30 % model error, 500 draws), nav-grade 0.95 -> 0.79.
  c.basis_surge_time_constant_s = R(0.5);
  c.fin_drag_n_per_mps2_rad2 = nps_auv2_nominal().fin_drag_n_per_mps2_rad2;
  return c;
}

ConfigError validate(const SpeedControllerConfig& c) {
  if (!positive(c.surge_mass_kg)) {
    return ConfigError::kBadPlantData;
  }
  if (!positive(c.feedback_gain_per_s) || !non_negative(c.adaptation_gain) ||
      !non_negative(c.leakage_s) || !valid_scale(c.saturated_adaptation_scale) ||
      !non_negative(c.basis_surge_time_constant_s)) {
    return ConfigError::kBadGain;
  }
  if (!math::is_finite(c.fin_drag_n_per_mps2_rad2) || c.fin_drag_n_per_mps2_rad2 > R(0)) {
    return ConfigError::kBadPlantData;
  }
  if (!math::is_finite(c.thrust_min_n) || !math::is_finite(c.thrust_max_n) ||
      !(c.thrust_min_n < c.thrust_max_n)) {
    return ConfigError::kBadLimit;
  }
  if (!network_config_valid<1, 7>(c.network)) {
    return ConfigError::kBadNetwork;
  }
  return ConfigError::kOk;
}

ConfigError SpeedController::configure(const Config& config) {
  const ConfigError error = validate(config);
  if (error != ConfigError::kOk) {
    return error;
  }
  config_ = config;
  network_.configure(config.network);
  basis_surge_filter_.set_time_constant(config.basis_surge_time_constant_s);
  fin_drag_per_m_rad2_ = math::div<Real>(config.fin_drag_n_per_mps2_rad2, config.surge_mass_kg);
  configured_ = true;
  reset();
  return ConfigError::kOk;
}

void SpeedController::reset() {
  network_.reset();
  state_ = State{};
  state_.weight_norm = network_.weight_norm();
  basis_surge_filter_.reset();
  last_ = Output{};
  last_.status = configured_ ? ControlStatus::kOk : ControlStatus::kNotConfigured;
}

SpeedController::Output SpeedController::update(const Inputs& in, Real dt_s) {
  if (const ControlStatus pre =
          precheck<5>(configured_, dt_s,
                      {in.surge_mps, in.surge_ref_mps, in.surge_ref_accel_mps2, in.rudder_rad,
                       in.stern_plane_rad});
      pre != ControlStatus::kOk) {
    return held(last_, pre);
  }
  Output out = last_;

  const Real u = limit(in.surge_mps, kMaxSpeedMps);
  const Real u_ref = limit(in.surge_ref_mps, kMaxSpeedMps);
  const Real u_ref_accel = limit(in.surge_ref_accel_mps2, kMaxAccel);
  const Real error = u - u_ref;

  // The basis's input: u low-passed (first order, backward Euler), or u itself.
  state_.basis_surge_mps =
      config_.basis_surge_time_constant_s > R(0) ? basis_surge_filter_.update(u, dt_s).value : u;
  const auto phi = network_.basis({state_.basis_surge_mps});

  // The fin-drag regressor u|u| (delta_r^2 + delta_s^2) [m^2/s^2 rad^2].
  const Real rudder = limit(in.rudder_rad, kMaxFinRad);
  const Real stern = limit(in.stern_plane_rad, kMaxFinRad);
  const Real fin_regressor = u * math::abs(u) * (rudder * rudder + stern * stern);
  const Real fin_drag = fin_drag_per_m_rad2_ * fin_regressor;  // [m/s^2]
  const Real f_hat = network_.output(phi) + fin_drag;

  // Eq. 7 on the error: cancel the estimate, feed back the error, feed forward du_d/dt.
  const Real thrust_unsat =
      config_.surge_mass_kg * (-f_hat - config_.feedback_gain_per_s * error + u_ref_accel);
  const Real thrust = math::clamp(thrust_unsat, config_.thrust_min_n, config_.thrust_max_n);
  const bool saturated = thrust_unsat > config_.thrust_max_n || thrust_unsat < config_.thrust_min_n;

  // Eq. 11: dW/dt = Gamma (Phi e_u - lambda (W - W0)), frozen/reduced while saturated.
  const Real scale = saturated ? config_.saturated_adaptation_scale : R(1);
  if (scale > R(0)) {
    network_.adapt(phi, error, config_.adaptation_gain * scale, config_.leakage_s, dt_s);
  }

  state_.error_mps = error;
  state_.f_hat_mps2 = f_hat;
  state_.fin_drag_mps2 = fin_drag;
  state_.weight_norm = network_.weight_norm();
  state_.thrust_unsat_n = thrust_unsat;
  state_.thrust_n = thrust;
  state_.adaptation_scale = scale;
  state_.saturated = saturated;

  out.thrust_n = thrust;
  out.saturated = saturated;
  out.status = ControlStatus::kOk;
  last_ = out;
  return out;
}

}  // namespace auv::core::inline AUV_CORE_VARIANT::control
