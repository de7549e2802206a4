// Adaptive RBF speed controller (paper Sec. 3.1, eqs. 3-15; PAPER_NOTES section 2).
//
// Model (eq. 3): m_u du/dt = X_uu u|u| + X_prop + d_u, m_u = m - X_udot > 0.
// With e_u = u - u_d and f_u = (X_uu u|u| + d_u) / m_u (eqs. 4-6, per unit mass):
//
//   f_hat  = W^T Phi(u)                                     RBF estimate of f_u (eq. 6)
//   X_prop = m_u_nom ( -f_hat - k_u e_u + du_d/dt )         (eq. 7, on the speed error)
//   dW/dt  = Gamma ( Phi e_u - lambda (W - W0) )           (eq. 11, sigma-modification)
//
// V = 1/2 e_u^2 + 1/2 W~^T Gamma^-1 W~ (W~ = W* - W) gives dV/dt = -k_u e_u^2 + e_u eps
// - lambda W~^T (W - W0): uniformly ultimately bounded (eqs. 12-15).
//
// Two departures in the tuned preset (docs/autopilot.md, "Speed"), both off in paper():
// - The basis is evaluated at the surge low-passed with `basis_surge_time_constant_s`, not
//   at the measured u: Phi(u + n) e_u correlates the INS's surge noise n with itself
//   (a bias of ~Phi' sigma^2 in W) and W^T Phi(u + n) passes n to the thrust.
// - The fin drag, a known part of d_u (X_drdr u|u| delta_r^2 + X_dsds u|u| delta_s^2 in
//   Healey's model), is added to the estimate with the nominal coefficient, on the fin
//   angles applied the tick before: f_hat = W^T Phi + X_dd u|u| (delta_r^2 + delta_s^2) /
//   m_u. The steering and diving laws work the fins against the navigation noise; without
//   the term that drag reaches the speed as a disturbance the network is too slow for.
//
// Output: total surge thrust of the two propellers [N], clamped to [thrust_min, thrust_max];
// PropellerMap turns it into rpm. While the thrust saturates the adaptation gain is
// multiplied by `saturated_adaptation_scale` (0: frozen, the default), because the
// cancellation in dV/dt assumed the computed thrust was applied.
#pragma once

#include "firmware/core/control/command_filter.hpp"
#include "firmware/core/control/control_status.hpp"
#include "firmware/core/rbf_network.hpp"
#include "firmware/core/real.hpp"

namespace auv::core::inline AUV_CORE_VARIANT::control {

struct SpeedControllerConfig {
  /// Input: surge speed u [m/s] (measured, or low-passed: basis_surge_time_constant_s).
  using Network = RbfNetwork<1, 7>;

  Real surge_mass_kg = R(0);                ///< m_u_nom = m - X_udot [kg] > 0
  Real feedback_gain_per_s = R(0);          ///< k_u [1/s] > 0
  Real adaptation_gain = R(0);              ///< Gamma [1/s^2] (W in m/s^2, e_u in m/s) >= 0
  Real leakage_s = R(0);                    ///< lambda [s] >= 0 (sigma-modification)
  Real thrust_min_n = R(0);                 ///< lower thrust limit [N] (< thrust_max)
  Real thrust_max_n = R(0);                 ///< upper thrust limit [N]
  Real saturated_adaptation_scale = R(0);   ///< gain factor while saturated, in [0, 1]
  Network::Config network{};                ///< basis over u; W0 = initial_weights
  Real basis_surge_time_constant_s = R(0);  ///< low-pass of u before the basis [s] (0: u)
  Real fin_drag_n_per_mps2_rad2 = R(0);     ///< X_dd = X_drdr = X_dsds, nominal (<= 0; 0: none)

  /// The paper's gains (Sec. 4: lambda_u = 1.2, k_u = 2.5, gamma_u = 1.8, W0 = 0) on the
  /// NPS AUV II: m_u = 6023 kg, thrust +-525.4 N (two propellers at +-2450 rpm).
  static SpeedControllerConfig paper();
  /// Ours: the PID's proportional gain (k_u = 0.5), gamma_u = 0.1, lambda_u = 0.01: the
  /// measured surge's noise moves the thrust a fifth as much, and at equilibrium the
  /// network carries ~99.6 % of f_u instead of ~29 % (speed_controller.cpp).
  static SpeedControllerConfig tuned();
};

class SpeedController {
 public:
  using Config = SpeedControllerConfig;

  struct Inputs {
    Real surge_mps = R(0);             ///< u, measured (relative to the water) [m/s]
    Real surge_ref_mps = R(0);         ///< u_d [m/s]
    Real surge_ref_accel_mps2 = R(0);  ///< du_d/dt [m/s^2]
    Real rudder_rad = R(0);            ///< rudder angle applied the tick before [rad]
    Real stern_plane_rad = R(0);       ///< stern plane angle applied the tick before [rad]
  };

  struct Output {
    Real thrust_n = R(0);  ///< total surge thrust of all propellers [N], saturated
    bool saturated = false;
    ControlStatus status = ControlStatus::kNotConfigured;
  };

  struct State {
    Real error_mps = R(0);         ///< e_u = u - u_d
    Real f_hat_mps2 = R(0);        ///< W^T Phi + fin_drag_mps2
    Real basis_surge_mps = R(0);   ///< the surge the basis was evaluated at
    Real fin_drag_mps2 = R(0);     ///< X_dd u|u| (delta_r^2 + delta_s^2) / m_u, fed forward
    Real weight_norm = R(0);       ///< |W|
    Real thrust_unsat_n = R(0);    ///< X_prop before the limits
    Real thrust_n = R(0);          ///< X_prop applied
    Real adaptation_scale = R(0);  ///< factor on Gamma this step (1, reduced, or 0 = frozen)
    bool saturated = false;
  };

  SpeedController() = default;
  explicit SpeedController(const Config& config) { (void)configure(config); }

  /// Applies a valid configuration and resets; an invalid one is refused and the previous
  /// configuration (if any) is kept.
  ConfigError configure(const Config& config);

  /// One control period of dt_s [s] (T = 0.1 s).
  [[nodiscard]] Output update(const Inputs& in, Real dt_s);

  /// Weights back to W0, telemetry cleared.
  void reset();

  [[nodiscard]] bool configured() const { return configured_; }
  [[nodiscard]] const State& state() const { return state_; }
  [[nodiscard]] const Config& config() const { return config_; }
  [[nodiscard]] const Config::Network& network() const { return network_; }

 private:
  Config config_{};
  Config::Network network_{};
  State state_{};
  Output last_{};
  bool configured_ = false;
  CommandFilter basis_surge_filter_{};  ///< u low-passed for the basis (its first sample: u)
  Real fin_drag_per_m_rad2_ = R(0);     ///< X_dd / m_u_nom [1/(m rad^2)], from the config
};

[[nodiscard]] ConfigError validate(const SpeedControllerConfig& config);

}  // namespace auv::core::inline AUV_CORE_VARIANT::control
