// Adaptive RBF steering controller with a robust term (paper Sec. 3.3.2, eqs. 45-66;
// PAPER_NOTES section 5).
//
// Model (eq. 46): dpsi/dt = r, dr/dt = f_psi(v) + b_psi delta_r + d_psi. With
// e = wrap(psi - psi_d) and the filtered error s = de/dt + K e (h(s) = s + K, eq. 48), the
// error dynamics are ds/dt = -K s + (f + b delta_r + d - d2psi_d/dt2 + K de/dt + K s)
// (eq. 49); P = Q / (2K) solves A^T P + P A = -Q with A = -K (eq. 50).
//
//   f_hat   = W^T Phi(r, v)                                   (eq. 53)
//   nu      = -kappa P s / (|P s| + lambda_psi)               (eq. 57)
//   delta_r = ( -f_hat + d2psi_d/dt2 - K de/dt - K s + nu ) / b_eff     (eq. 66)
//   dW/dt   = gamma1 Phi P s,             projected onto |W| <= w0      (eq. 59)
//   db/dt   = gamma2 rho delta_r P s,     projected onto [b_min, b_max] (eq. 59)
//
// b_eff = b_hat rho with rho = (max(u, u_min) / u_ref)^2 when `scale_b_with_speed2` (the
// rudder moment is N_dr u^2, so one b_hat, the effectiveness at u_ref, holds at every
// speed), else rho = 1. V = 1/2 P s^2 + W~^2 / (2 gamma1) + b~^2 / (2 gamma2) with
// W~ = W* - W, b~ = b - b_hat: the laws cancel the W~ and b~ terms whatever the sign of b
// (eq. 62), and dV/dt <= |P s| (|Delta f| + |d| - kappa) + kappa lambda_psi (eqs. 63-65).
// The sign of b only matters for 1/b_eff: [b_min, b_max] holds the true b, excludes 0 and
// has its sign (NPS AUV II: b < 0, a positive rudder turns the vehicle to port); clipping
// to a convex set that holds b never increases |b~|, so V still decreases.
// While the rudder saturates the adaptation gains are multiplied by
// `saturated_adaptation_scale` (0: frozen); below u_min adaptation is frozen.
#pragma once

#include "firmware/core/control/control_status.hpp"
#include "firmware/core/rbf_network.hpp"
#include "firmware/core/real.hpp"

namespace auv::core::inline AUV_CORE_VARIANT::control {

struct SteeringControllerConfig {
  /// Inputs: [yaw rate r [rad/s], sway speed v [m/s]], the states f_psi depends on.
  using Network = RbfNetwork<2, 15>;

  Real k_per_s = R(0);                     ///< K > 0 (h(s) = s + K)
  Real lyapunov_q = R(0);                  ///< Q > 0; P = Q / (2K)
  Real kappa_rps2 = R(0);                  ///< robust gain kappa >= |Delta f| + |d| [rad/s^2], >= 0
  Real lambda_psi_rps = R(0);              ///< boundary layer lambda_psi on P s > 0
  Real gamma1 = R(0);                      ///< network adaptation gain >= 0
  Real gamma2 = R(0);                      ///< b_hat adaptation gain >= 0
  Real b_initial_rps2_per_rad = R(0);      ///< b_hat(0) at u_ref [1/s^2 per rad], != 0
  Real b_min_rps2_per_rad = R(0);          ///< b_hat lower bound; [b_min, b_max] excludes 0
  Real b_max_rps2_per_rad = R(0);          ///< b_hat upper bound
  Real b_ref_speed_mps = R(0);             ///< u_ref at which b_hat is expressed > 0
  bool scale_b_with_speed2 = true;         ///< b_eff = b_hat (u / u_ref)^2
  Real rudder_limit_rad = R(0);            ///< |delta_r| bound > 0
  Real min_speed_mps = R(0);               ///< u_min of the low-speed guard > 0
  Real saturated_adaptation_scale = R(0);  ///< gain factor while saturated, in [0, 1]
  /// d2psi_d/dt2 of eq. 66 through a first-order low-pass of this time constant [s], 0 =
  /// none (the paper's law). The heading reference's acceleration is omega^2 times the
  /// noise on psi_d, which INS position and velocity noise put there (docs/autopilot.md).
  Real accel_ff_time_constant_s = R(0);
  /// Gain L [1/s] of the yaw-rate observer, 0 = the measured r used as it is (the paper's
  /// law). The observer predicts r with the law's own model, dr/dt = f_hat(r_hat, v) +
  /// b_eff delta_r (eq. 46, the network and b_hat as adapted), and corrects with
  /// L (r - r_hat): the law then acts on less of the INS's rate noise (docs/autopilot.md,
  /// "Steering"; a model that is wrong delays the estimate instead).
  Real rate_observer_gain_per_s = R(0);
  /// Weight of the observer's error in the adaptation (composite adaptation): the network
  /// and b_hat adapt on P s + w L (r - r_hat), so that they learn the yaw dynamics the
  /// observer predicts with, not only what zeroes s. 0 = on P s alone.
  Real rate_observer_adaptation_weight = R(0);
  Network::Config network{};

  /// The paper's gains (Sec. 4, printed under "diving", PAPER_NOTES section 5): K = 2.8,
  /// lambda_psi = 0.1, gamma1 = 2, gamma2 = 1.5, W0 = 0; Q = 2K (P = 1) and kappa = 0.02
  /// rad/s^2 are ours (README); b from the NPS AUV II data: -0.154 1/s^2 at 1.8 m/s.
  static SteeringControllerConfig paper();
  /// K matched to the rudder authority of this vehicle (README).
  static SteeringControllerConfig tuned();
};

class SteeringController {
 public:
  using Config = SteeringControllerConfig;

  struct Inputs {
    Real heading_rad = R(0);             ///< psi [rad]
    Real heading_ref_rad = R(0);         ///< psi_d [rad]
    Real heading_ref_rate_rps = R(0);    ///< dpsi_d/dt [rad/s]
    Real heading_ref_accel_rps2 = R(0);  ///< d2psi_d/dt2 [rad/s^2]
    Real yaw_rate_rps = R(0);            ///< r [rad/s]
    Real surge_mps = R(0);               ///< u (relative to the water) [m/s]
    Real sway_mps = R(0);                ///< v (relative to the water) [m/s]
  };

  struct Output {
    Real rudder_rad = R(0);  ///< delta_r, saturated
    bool saturated = false;
    ControlStatus status = ControlStatus::kNotConfigured;
  };

  struct State {
    Real heading_error_rad = R(0);         ///< e = wrap(psi - psi_d)
    Real heading_error_rate_rps = R(0);    ///< de/dt = r - dpsi_d/dt (r: the observer's if on)
    Real yaw_rate_used_rps = R(0);         ///< r as the law used it (observed or measured)
    Real filtered_error_rps = R(0);        ///< s = de/dt + K e (the paper's e_psi in 49-66)
    Real robust_term_rps2 = R(0);          ///< nu
    Real accel_ff_rps2 = R(0);             ///< d2psi_d/dt2 as used (after its low-pass)
    Real f_hat_rps2 = R(0);                ///< W^T Phi
    Real weight_norm = R(0);               ///< |W|
    Real b_hat_rps2_per_rad = R(0);        ///< b_hat at u_ref
    Real b_effective_rps2_per_rad = R(0);  ///< b_hat rho used this step
    Real rudder_unsat_rad = R(0);
    Real rudder_rad = R(0);
    Real adaptation_scale = R(0);  ///< factor on gamma1, gamma2 this step (0 = frozen)
    bool saturated = false;
    bool low_speed = false;
  };

  SteeringController() = default;
  explicit SteeringController(const Config& config) { (void)configure(config); }

  ConfigError configure(const Config& config);
  [[nodiscard]] Output update(const Inputs& in, Real dt_s);
  /// Weights back to W0, b_hat back to its initial value, telemetry cleared.
  void reset();

  [[nodiscard]] bool configured() const { return configured_; }
  [[nodiscard]] const State& state() const { return state_; }
  [[nodiscard]] const Config& config() const { return config_; }
  [[nodiscard]] const Config::Network& network() const { return network_; }

 private:
  /// The yaw rate the law uses this step: the measured one, or the observer's estimate
  /// (Config::rate_observer_gain_per_s), updated here.
  Real observed_rate(Real r_measured, Real dt_s);

  Config config_{};
  Config::Network network_{};
  Real p_ = R(0);           ///< P = Q / (2K)
  FineReal b_hat_ = RF(0);  ///< at u_ref (adapted in steps far below Real's LSB)
  Real accel_ff_ = R(0);    ///< the low-passed d2psi_d/dt2
  bool accel_ff_started_ = false;
  Real rate_hat_rps_ = R(0);     ///< the observer's r
  Real rate_observer_g_ = R(0);  ///< 1 - exp(-L T) for T = rate_observer_dt_s_
  Real rate_observer_dt_s_ = R(0);
  bool rate_observer_started_ = false;
  State state_{};
  Output last_{};
  bool configured_ = false;
};

[[nodiscard]] ConfigError validate(const SteeringControllerConfig& config);

}  // namespace auv::core::inline AUV_CORE_VARIANT::control
