// Adaptive RBF steering controller with a robust term (paper Sec. 3.3.2).
#include "firmware/core/control/steering_controller.hpp"

#include "firmware/core/control/law_support.hpp"
#include "firmware/core/control/nps_auv2_nominal.hpp"
#include "firmware/core/math.hpp"

namespace auv::core::inline AUV_CORE_VARIANT::control {

namespace {

SteeringControllerConfig nps_common() {
  const NpsAuv2Nominal n = nps_auv2_nominal();
  const Real u_ref = n.design_speed_mps;
  // b_psi = N_dr u^2 / (I_z - N_rdot) = -0.154 1/s^2 per rad at 1.8 m/s.
  const Real b_nominal =
      math::div<Real>(n.rudder_moment_nm_per_rad_mps2 * u_ref * u_ref, n.yaw_inertia_kgm2);
  SteeringControllerConfig c;
  c.b_ref_speed_mps = u_ref;
  c.scale_b_with_speed2 = true;
  c.b_initial_rps2_per_rad = b_nominal;
  // The true effectiveness is trusted within a factor of 3 either way; the interval keeps
  // the known sign (negative here) and stays away from 0.
  c.b_min_rps2_per_rad = math::min(R(3) * b_nominal, b_nominal / R(3));
  c.b_max_rps2_per_rad = math::max(R(3) * b_nominal, b_nominal / R(3));
  c.rudder_limit_rad = R(0.349066);  // 20 deg
  c.min_speed_mps = R(0.5);
  c.saturated_adaptation_scale = R(0);
  // Kappa >= |Delta f| + |d|: the residual after the network has learnt the slow part.
  // Sway coupling N_v u v / I' ~ 0.05 v (v up to 0.2 m/s in a turn) and current-induced
  // moments are ~0.01 rad/s^2; 0.02 is 37 % of the rudder authority |b| 0.349 = 0.054, so
  // the robust term alone never saturates the rudder.
  c.kappa_rps2 = R(0.02);
  // x = [r, v]: 5 x 3 nodes over r in +-0.1 rad/s (full rudder holds ~0.1 rad/s at 1.8
  // m/s) and v in +-0.3 m/s; |f_psi| <= 0.56 r + 0.05 |v| + |d| ~ 0.1 rad/s^2, so w0 = 0.3.
  c.network = make_grid_network<2, 15>({R(-0.1), R(-0.3)}, {R(0.1), R(0.3)}, {5, 3},
                                       {R(0.05), R(0.3)}, R(0.3));
  return c;
}

}  // namespace

SteeringControllerConfig SteeringControllerConfig::paper() {
  SteeringControllerConfig c = nps_common();
  c.k_per_s = R(2.8);
  c.lyapunov_q = R(2) * c.k_per_s;  // P = 1: lambda_psi and the gammas act on s itself
  c.lambda_psi_rps = R(0.1);
  c.gamma1 = R(2);
  c.gamma2 = R(1.5);
  return c;
}

SteeringControllerConfig SteeringControllerConfig::tuned() {
  SteeringControllerConfig c = nps_common();
  // delta_r b = -2K de/dt - K^2 e + ...: with K = 0.6 the rudder stays linear for heading
  // errors up to |b| 0.349 / K^2 = 0.15 rad (8.6 deg) instead of 0.4 deg at K = 2.8.
  c.k_per_s = R(0.6);
  c.lyapunov_q = R(2) * c.k_per_s;
  c.lambda_psi_rps = R(0.1);
  // Adaptation below the loop bandwidth: sqrt(gamma1 |Phi|^2 P) ~ 0.4 rad/s < K.
  c.gamma1 = R(0.1);
  c.gamma2 = R(0.05);
  // The reference's acceleration low-passed (1 s): it is omega^2 times the noise on psi_d,
  // and with a MEMS INS it alone saturated the rudder a third of the time on the spiral.
  c.accel_ff_time_constant_s = R(0.3);
  // The yaw rate observed (L = 3 1/s) and the network and b_hat adapting on its error too
  // (w = 3): the law acts on less of the INS's rate noise, and the network learns the yaw
  // dynamics the observer predicts with. On the +-30 % campaigns the median cross-track
  // ratio against the PID went 0.89 -> 0.79 (nav-grade spiral) and 1.10 -> 0.99 (MEMS);
  // from rest under the paper's conditions the approach overshoots 7 cm further
  // (docs/robustness.md, session 9).
  c.rate_observer_gain_per_s = R(3);
  c.rate_observer_adaptation_weight = R(3);
  return c;
}

ConfigError validate(const SteeringControllerConfig& c) {
  if (!positive(c.k_per_s) || !positive(c.lyapunov_q) || !non_negative(c.kappa_rps2) ||
      !positive(c.lambda_psi_rps) || !non_negative(c.gamma1) || !non_negative(c.gamma2) ||
      !valid_scale(c.saturated_adaptation_scale) || !non_negative(c.accel_ff_time_constant_s) ||
      !non_negative(c.rate_observer_gain_per_s) ||
      !non_negative(c.rate_observer_adaptation_weight)) {
    return ConfigError::kBadGain;
  }
  const Real b0 = c.b_initial_rps2_per_rad;
  const Real lo = c.b_min_rps2_per_rad;
  const Real hi = c.b_max_rps2_per_rad;
  const bool interval_ok = math::is_finite(lo) && math::is_finite(hi) && lo < hi &&
                           (lo > R(0) || hi < R(0)) && b0 >= lo && b0 <= hi;
  if (!interval_ok || !positive(c.b_ref_speed_mps)) {
    return ConfigError::kBadPlantData;
  }
  if (!positive(c.rudder_limit_rad)) {
    return ConfigError::kBadLimit;
  }
  if (!positive(c.min_speed_mps)) {
    return ConfigError::kBadSpeedGuard;
  }
  if (!network_config_valid<2, 15>(c.network)) {
    return ConfigError::kBadNetwork;
  }
  return ConfigError::kOk;
}

ConfigError SteeringController::configure(const Config& config) {
  const ConfigError error = validate(config);
  if (error != ConfigError::kOk) {
    return error;
  }
  config_ = config;
  network_.configure(config.network);
  p_ = config.lyapunov_q / (R(2) * config.k_per_s);  // eq. 50 with A = -K
  configured_ = true;
  reset();
  return ConfigError::kOk;
}

void SteeringController::reset() {
  network_.reset();
  b_hat_ = FineReal(config_.b_initial_rps2_per_rad);
  accel_ff_ = R(0);
  accel_ff_started_ = false;
  rate_hat_rps_ = R(0);
  rate_observer_g_ = R(0);
  rate_observer_dt_s_ = R(0);
  rate_observer_started_ = false;
  state_ = State{};
  state_.weight_norm = network_.weight_norm();
  state_.b_hat_rps2_per_rad = Real(b_hat_);
  state_.b_effective_rps2_per_rad = Real(b_hat_);
  last_ = Output{};
  last_.status = configured_ ? ControlStatus::kOk : ControlStatus::kNotConfigured;
}

Real SteeringController::observed_rate(Real r_measured, Real dt_s) {
  const Real gain = config_.rate_observer_gain_per_s;
  if (!(gain > R(0))) {
    return r_measured;
  }
  if (!rate_observer_started_) {
    rate_hat_rps_ = r_measured;
    rate_observer_started_ = true;
    return rate_hat_rps_;
  }
  // Eq. 46 as the law used it last step, f_hat + b_eff delta_r: the acceleration it
  // expected over the period just flown, with the rudder it applied; corrected towards the
  // measurement. (The law's own f_hat, not the network evaluated again at r_hat: one basis
  // of 15 exponentials per step instead of two.)
  const Real predicted_accel =
      state_.f_hat_rps2 + state_.b_effective_rps2_per_rad * state_.rudder_rad;
  // dr_hat/dt = a + L (r - r_hat) over one period with a and r held (zero-order hold),
  // solved exactly: r_hat += g (r - r_hat) + (g / L) a, g = 1 - exp(-L T). Euler's L T
  // (0.3 at 10 Hz) made the law differ between 10 and 100 Hz by more than its other O(T)
  // terms (tests/autopilot/test_control_period.cpp). g is kept while T stays the same.
  if (!(dt_s == rate_observer_dt_s_)) {
    rate_observer_g_ = R(1) - math::exp(-gain * dt_s);
    rate_observer_dt_s_ = dt_s;
  }
  const Real g = rate_observer_g_;
  rate_hat_rps_ = limit(
      rate_hat_rps_ + g * (r_measured - rate_hat_rps_) + (g / gain) * predicted_accel, kMaxRateRps);
  return rate_hat_rps_;
}

SteeringController::Output SteeringController::update(const Inputs& in, Real dt_s) {
  if (const ControlStatus pre =
          precheck<7>(configured_, dt_s,
                      {in.heading_rad, in.heading_ref_rad, in.heading_ref_rate_rps,
                       in.heading_ref_accel_rps2, in.yaw_rate_rps, in.surge_mps, in.sway_mps});
      pre != ControlStatus::kOk) {
    return held(last_, pre);
  }
  Output out = last_;
  const Config& c = config_;

  const Real surge = limit(in.surge_mps, kMaxSpeedMps);
  const Real sway = limit(in.sway_mps, kMaxSpeedMps);
  const Real r_measured = limit(in.yaw_rate_rps, kMaxRateRps);
  const Real r = observed_rate(r_measured, dt_s);
  const Real r_ref = limit(in.heading_ref_rate_rps, kMaxRateRps);
  const Real accel_ref_in = limit(in.heading_ref_accel_rps2, kMaxAccel);
  if (!accel_ff_started_ || !(c.accel_ff_time_constant_s > R(0))) {
    accel_ff_ = accel_ref_in;
    accel_ff_started_ = true;
  } else {
    const Real alpha = math::min(R(1), dt_s / c.accel_ff_time_constant_s);
    accel_ff_ += alpha * (accel_ref_in - accel_ff_);
  }
  const Real accel_ref = accel_ff_;

  // Eqs. 47-49: heading error (wrapped: the short way round) and the filtered error.
  const Real e = math::wrap_pi(math::wrap_pi(in.heading_rad) - math::wrap_pi(in.heading_ref_rad));
  const Real e_rate = r - r_ref;
  const Real s = e_rate + c.k_per_s * e;
  const Real ps = p_ * s;

  // Low-speed guard on the effectiveness: b_eff = b_hat (u0 / u_ref)^2, u0 >= u_min.
  const bool low_speed = surge < c.min_speed_mps;
  const Real u0 = math::max(surge, c.min_speed_mps);
  const Real speed_ratio = u0 / c.b_ref_speed_mps;
  const Real rho = c.scale_b_with_speed2 ? speed_ratio * speed_ratio : R(1);
  const Real b_eff = math::mul<Real>(b_hat_, rho);

  const auto phi = network_.basis({r, sway});
  const Real f_hat = network_.output(phi);                                  // eq. 53
  const Real nu = -c.kappa_rps2 * ps / (math::abs(ps) + c.lambda_psi_rps);  // eq. 57

  // Eq. 66 written for the filtered error s (PAPER_NOTES section 5).
  const Real rudder_unsat = (-f_hat + accel_ref - c.k_per_s * e_rate - c.k_per_s * s + nu) / b_eff;
  const Real rudder = math::clamp(rudder_unsat, -c.rudder_limit_rad, c.rudder_limit_rad);
  const bool saturated = rudder != rudder_unsat;

  // Eq. 59, with the applied rudder; projections keep |W| <= w0 and b_hat in [b_min, b_max].
  const Real scale = low_speed ? R(0) : (saturated ? c.saturated_adaptation_scale : R(1));
  if (scale > R(0)) {
    const Real adapt_on =
        ps + c.rate_observer_adaptation_weight * c.rate_observer_gain_per_s * (r_measured - r);
    network_.adapt(phi, adapt_on, c.gamma1 * scale, R(0), dt_s);
    const FineReal b_rate = math::mul<FineReal>(c.gamma2 * scale * rho * rudder, adapt_on);
    b_hat_ = math::clamp(b_hat_ + math::mul<FineReal>(b_rate, dt_s), FineReal(c.b_min_rps2_per_rad),
                         FineReal(c.b_max_rps2_per_rad));
  }

  state_.heading_error_rad = e;
  state_.heading_error_rate_rps = e_rate;
  state_.yaw_rate_used_rps = r;
  state_.filtered_error_rps = s;
  state_.robust_term_rps2 = nu;
  state_.accel_ff_rps2 = accel_ref;
  state_.f_hat_rps2 = f_hat;
  state_.weight_norm = network_.weight_norm();
  state_.b_hat_rps2_per_rad = Real(b_hat_);
  state_.b_effective_rps2_per_rad = b_eff;
  state_.rudder_unsat_rad = rudder_unsat;
  state_.rudder_rad = rudder;
  state_.adaptation_scale = scale;
  state_.saturated = saturated;
  state_.low_speed = low_speed;

  out.rudder_rad = rudder;
  out.saturated = saturated;
  out.status = ControlStatus::kOk;
  last_ = out;
  return out;
}

}  // namespace auv::core::inline AUV_CORE_VARIANT::control
