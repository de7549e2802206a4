// Adaptive RBF backstepping diving controller with command filters (paper Sec. 3.2,
// eqs. 16-42; PAPER_NOTES section 3; dynamic surface control for the derivatives).
//
// Reduced model at surge speed u0 (eq. 17): dz/dt = -u0 theta + dz_1, dtheta/dt = q,
// dq/dt = f_q + b M_Ty, b = 1/(I_y - M_qdot), M_Ty = M_ds u^2 delta_s (eq. 16).
// States (eq. 18): zeta = [z, -u0 theta, -u0 q]; u0 = max(u, u_min) (low-speed guard).
//
//   Step 1  Z1 = z - z_d
//           alpha1 = -c1 Z1 + dz_d/dt - W1^T Phi(x),   clamped to +-u0 theta_max  (eqs. 20-27)
//           dW1/dt = Gamma1 ( Phi Z1 - sigma1 W1 )                              (eq. 30)
//   Step 2  Z2 = zeta2 - alpha1
//           alpha2 = -k12 v1 - c2 Z2 + dalpha1/dt,     clamped to +-u0 q_max    (eqs. 31-32)
//   Step 3  Z3 = zeta3 - alpha2
//           M_Ty = ( k23 v2 + c3 Z3 - u0 W2^T Phi(x) - dalpha2/dt ) / (u0 b)    (eqs. 35-38)
//           dW2/dt = Gamma2 ( -Phi Z3 - sigma3 W2 )                             (eq. 41)
//           delta_s = M_Ty / (M_ds max(u, u_min)^2), saturated to +-delta_max
//
// v1 = Z1 + (alpha1_raw - alpha1)/c1 and v2 = Z2 + (alpha2_raw - alpha2)/c2 are the errors
// the clamped virtual controls stand for (= Z1, Z2 while nothing is clamped): the cross
// terms use them, so that a large depth error cannot push the pitch past its limit.
// dalpha_i/dt come from first-order command filters (CommandFilter), not from
// differentiating the networks. W1 estimates the heave disturbance dz_1 [m/s], W2 the pitch
// dynamics f_q [rad/s^2]; both take x = [theta, q], the states those functions depend on.
//
// k12, k23 are the weights of a scaled Lyapunov function V = 1/2 Z1^2 + Z2^2/(2 k12) +
// Z3^2/(2 k12 k23) + network terms; the paper's (and PAPER_NOTES') design is k12 = k23 = 1.
// Adaptation is multiplied by `saturated_adaptation_scale` (0: frozen) while the stern
// plane saturates (both networks) or alpha1 is clamped (W1), and frozen below u_min.
//
// b ~ 2e-5 is a SmallReal, M_ds, M_Ty and M_ds u0^2 are LargeReal (real.hpp): the
// fixed-point build holds each in its own format and forms u0 b, M_Ty = num / (u0 b) and
// M_Ty / (M_ds u0^2) with one rounding each into the format of the result.
#pragma once

#include "firmware/core/complementary_filter.hpp"
#include "firmware/core/control/command_filter.hpp"
#include "firmware/core/control/control_status.hpp"
#include "firmware/core/rbf_network.hpp"
#include "firmware/core/real.hpp"

namespace auv::core::inline AUV_CORE_VARIANT::control {

struct DivingControllerConfig {
  /// Inputs of both networks: [pitch theta [rad], pitch rate q [rad/s]].
  using Network = RbfNetwork<2, 15>;

  Real c1_per_s = R(0);                            ///< c1 > 0
  Real c2_per_s = R(0);                            ///< c2 > 0
  Real c3_per_s = R(0);                            ///< c3 > 0
  Real k12_per_s2 = R(1);                          ///< weight of Z1 in alpha2 (paper: 1) > 0
  Real k23_per_s2 = R(1);                          ///< weight of Z2 in M_Ty (paper: 1) > 0
  Real gamma1 = R(0);                              ///< Gamma1 >= 0 [1/s^2]: dW1/dt per Z1
  Real gamma2 = R(0);                              ///< Gamma2 >= 0 [rad/(m s)]: dW2/dt per Z3
  Real sigma1 = R(0);                              ///< sigma1 >= 0: leakage of W1
  Real sigma3 = R(0);                              ///< sigma3 >= 0: leakage of W2
  SmallReal b_per_kgm2 = RS(0);                    ///< b = 1/(I_y - M_qdot) [1/(kg m^2)] > 0
  LargeReal stern_moment_nm_per_rad_mps2 = RL(0);  ///< M_ds [N m/(rad (m/s)^2)], != 0 (NPS: < 0)
  Real filter_time_constant_s = R(0.2);            ///< tau of the command filters (>= 2 T)
  Real pitch_limit_rad = R(0);                     ///< |theta_d| = |alpha1| / u0 bound > 0
  Real pitch_rate_limit_rps = R(0);                ///< |q_d| = |alpha2| / u0 bound > 0
  Real stern_limit_rad = R(0);                     ///< |delta_s| bound > 0
  Real min_speed_mps = R(0);                       ///< u_min of the low-speed guard > 0
  Real saturated_adaptation_scale = R(0);          ///< gain factor while saturated, in [0, 1]
  /// Navigation pre-filter (complementary_filter.hpp): the depth from itself and the
  /// measured depth rate, crossover [rad/s], 0 = off (the paper's law); the law then reads
  /// the filtered depth.
  Real depth_filter_rps = R(0);
  Network::Config disturbance_network{};  ///< W1: dz_1 [m/s]
  Network::Config pitch_network{};        ///< W2: f_q [rad/s^2]

  /// The paper's gains (Sec. 4, printed under "steering", PAPER_NOTES section 3):
  /// c = (5, 12, 10), Gamma1 = Gamma2 = 1.5, sigma1 = sigma3 = 0.5, k12 = k23 = 1, W0 = 0;
  /// b and M_ds from the NPS AUV II data (b = 1/50022 = 2.0e-5, M_ds = -3128).
  static DivingControllerConfig paper();
  /// Gains scaled to what the stern plane of this vehicle can do at 1.8 m/s (README).
  static DivingControllerConfig tuned();
};

class DivingController {
 public:
  using Config = DivingControllerConfig;

  struct Inputs {
    Real depth_m = R(0);             ///< z (down positive) [m]
    Real depth_ref_m = R(0);         ///< z_d [m]
    Real depth_ref_rate_mps = R(0);  ///< dz_d/dt [m/s]
    Real pitch_rad = R(0);           ///< theta (nose up positive) [rad]
    Real pitch_rate_rps = R(0);      ///< q [rad/s]
    Real surge_mps = R(0);           ///< u (relative to the water) [m/s]
    /// A pitch known to be needed beyond the path's own (ALOS's vertical crab angle alpha_hat,
    /// guidance/adaptive_los.hpp) [rad]: alpha1 asks for -u0 (theta + it); 0 = the paper's law.
    Real pitch_offset_rad = R(0);
    Real depth_rate_mps = R(0);  ///< measured dz/dt [m/s] (read only by the depth pre-filter)
  };

  struct Output {
    Real stern_plane_rad = R(0);  ///< delta_s, saturated
    bool saturated = false;
    ControlStatus status = ControlStatus::kNotConfigured;
  };

  struct State {
    Real speed_used_mps = R(0);          ///< u0 = max(u, u_min)
    Real z1_m = R(0);                    ///< Z1 = z - z_d
    Real z2_mps = R(0);                  ///< Z2 = -u0 theta - alpha1
    Real z3_mps2 = R(0);                 ///< Z3 = -u0 q - alpha2
    Real v1_m = R(0);                    ///< compensated Z1 (= Z1 unless alpha1 is clamped)
    Real v2_mps = R(0);                  ///< compensated Z2 (= Z2 unless alpha2 is clamped)
    Real alpha1_mps = R(0);              ///< virtual control 1 (after its clamp)
    Real alpha2_mps2 = R(0);             ///< virtual control 2 (after its clamp)
    Real alpha1_rate_mps2 = R(0);        ///< filtered dalpha1/dt
    Real alpha2_rate_mps3 = R(0);        ///< filtered dalpha2/dt
    Real pitch_command_rad = R(0);       ///< theta_d = -alpha1 / u0
    Real pitch_rate_command_rps = R(0);  ///< q_d = -alpha2 / u0
    Real dz_hat_mps = R(0);              ///< W1^T Phi (estimate of dz_1)
    Real fq_hat_rps2 = R(0);             ///< W2^T Phi (estimate of f_q)
    Real w1_norm = R(0);
    Real w2_norm = R(0);
    LargeReal moment_cmd_nm = RL(0);  ///< M_Ty
    Real stern_unsat_rad = R(0);      ///< delta_s before the limit
    Real stern_rad = R(0);            ///< delta_s applied
    Real adaptation_scale1 = R(0);    ///< factor on Gamma1 this step (0 = frozen)
    Real adaptation_scale2 = R(0);    ///< factor on Gamma2 this step
    bool saturated = false;           ///< stern plane at its limit
    bool alpha1_limited = false;      ///< pitch command clamped
    bool alpha2_limited = false;      ///< pitch-rate command clamped
    bool low_speed = false;           ///< u < u_min: guard active, adaptation frozen
  };

  DivingController() = default;
  explicit DivingController(const Config& config) { (void)configure(config); }

  ConfigError configure(const Config& config);
  [[nodiscard]] Output update(const Inputs& in, Real dt_s);
  /// Weights back to W0, command filters restart on their next input, telemetry cleared.
  void reset();

  [[nodiscard]] bool configured() const { return configured_; }
  [[nodiscard]] const State& state() const { return state_; }
  [[nodiscard]] const Config& config() const { return config_; }
  [[nodiscard]] const Config::Network& disturbance_network() const { return w1_; }
  [[nodiscard]] const Config::Network& pitch_network() const { return w2_; }

 private:
  Config config_{};
  Config::Network w1_{};
  Config::Network w2_{};
  ComplementaryFilter depth_filter_{};
  CommandFilter filter1_{};
  CommandFilter filter2_{};
  State state_{};
  Output last_{};
  bool configured_ = false;
};

[[nodiscard]] ConfigError validate(const DivingControllerConfig& config);

}  // namespace auv::core::inline AUV_CORE_VARIANT::control
