// Baseline heading autopilot: PID heading -> rudder, derivative on the measured yaw rate,
// conditional-integration anti-windup (the conventional design the adaptive steering law
// is compared against).
//
//   e = wrap(psi - psi_d),  delta_r = -sign(b) * clamp( kp e + I + kd (r - r_d) ),  dI = ki e
//
// sign(b) is the sign of the rudder effectiveness (dr/dt per +delta_r); NPS AUV II: -1 (a
// positive rudder turns the vehicle to port), so delta_r = kp e + ...: a heading too far to
// starboard (e > 0) gives a positive rudder. r_d is the reference yaw rate (0 for pure
// derivative on measurement); it comes from a smooth reference model, so no kick.
#pragma once

#include "firmware/core/control/control_status.hpp"
#include "firmware/core/control/pid.hpp"
#include "firmware/core/real.hpp"

namespace auv::core::inline AUV_CORE_VARIANT::control {

struct BaselineHeadingConfig {
  PidConfig pid{};  ///< on e [rad] -> |rudder| [rad]; limits = +-rudder limit
  Real rudder_effectiveness_sign = R(-1);  ///< sign of b_psi: +1 or -1

  /// NPS AUV II at 1.8 m/s: pole placement on dr/dt = -a r + b delta_r (a = 0.558 1/s,
  /// b = -0.154 1/s^2): omega = 0.9 rad/s (retuned on the 6-DOF plant), zeta = 0.9,
  /// integral zero at omega / 5.
  static BaselineHeadingConfig nps_auv2();
};

class BaselineHeading {
 public:
  using Config = BaselineHeadingConfig;

  struct Inputs {
    Real heading_rad = R(0);           ///< psi
    Real heading_ref_rad = R(0);       ///< psi_d
    Real heading_ref_rate_rps = R(0);  ///< r_d (0: derivative on the measurement only)
    Real yaw_rate_rps = R(0);          ///< r
  };

  struct Output {
    Real rudder_rad = R(0);
    bool saturated = false;
    ControlStatus status = ControlStatus::kNotConfigured;
  };

  struct State {
    Real heading_error_rad = R(0);
    Real rate_error_rps = R(0);
    Pid::State pid{};
  };

  BaselineHeading() = default;
  explicit BaselineHeading(const Config& config) { (void)configure(config); }

  ConfigError configure(const Config& config);
  [[nodiscard]] Output update(const Inputs& in, Real dt_s);
  void reset();

  [[nodiscard]] bool configured() const { return configured_; }
  [[nodiscard]] const State& state() const { return state_; }
  [[nodiscard]] const Config& config() const { return config_; }

 private:
  Config config_{};
  Pid pid_{};
  State state_{};
  Output last_{};
  bool configured_ = false;
};

}  // namespace auv::core::inline AUV_CORE_VARIANT::control
