// PID with output limits and conditional-integration anti-windup, for the baseline
// autopilot (the conventional design the adaptive laws are compared against).
//
//   out = clamp( ff + kp e + I + kd e_rate , out_min, out_max ),  dI/dt = ki e
//
// The integral is kept in output units (I, not the integral of e), so that retuning ki does
// not bump the output, and |I| <= integral_limit. Anti-windup: a step of the integrator is
// taken only if the output it gives is inside the limits, or if it moves the integrator
// back towards them (conditional integration / clamping). The derivative is of whatever
// rate the caller passes: the baselines pass a measured rate (yaw rate, pitch rate), so a
// step of the reference gives no derivative kick.
#pragma once

#include "firmware/core/control/control_status.hpp"
#include "firmware/core/real.hpp"

namespace auv::core::inline AUV_CORE_VARIANT::control {

struct PidConfig {
  Real kp = R(0);              ///< [out / error]
  Real ki = R(0);              ///< [out / (error s)]
  Real kd = R(0);              ///< [out / (error / s)]
  Real integral_limit = R(0);  ///< |I| bound [out units] >= 0
  Real output_min = R(0);      ///< lower output limit (< output_max)
  Real output_max = R(0);      ///< upper output limit
};

[[nodiscard]] ConfigError validate(const PidConfig& config);

class Pid {
 public:
  struct State {
    Real integral = R(0);      ///< I [out units]
    Real output_unsat = R(0);  ///< before the limits
    Real output = R(0);        ///< after the limits
    bool saturated = false;
    bool integrating = false;  ///< the last step moved the integrator
  };

  Pid() = default;
  explicit Pid(const PidConfig& config) { (void)configure(config); }

  /// Applies a valid configuration and resets; an invalid one is refused.
  ConfigError configure(const PidConfig& config);

  /// One step of dt_s > 0 with error e, its rate, and a feedforward in output units. The
  /// caller checks dt_s and finiteness (the baseline wrappers do).
  Real update(Real error, Real error_rate, Real feedforward, Real dt_s);

  void reset() { state_ = State{}; }

  [[nodiscard]] bool configured() const { return configured_; }
  [[nodiscard]] const State& state() const { return state_; }
  [[nodiscard]] const PidConfig& config() const { return config_; }

 private:
  PidConfig config_{};
  State state_{};
  bool configured_ = false;
};

}  // namespace auv::core::inline AUV_CORE_VARIANT::control
