// PID with conditional-integration anti-windup.
#include "firmware/core/control/pid.hpp"

#include "firmware/core/control/law_support.hpp"
#include "firmware/core/math.hpp"

namespace auv::core::inline AUV_CORE_VARIANT::control {

ConfigError validate(const PidConfig& c) {
  if (!non_negative(c.kp) || !non_negative(c.ki) || !non_negative(c.kd) ||
      !non_negative(c.integral_limit)) {
    return ConfigError::kBadGain;
  }
  if (!math::is_finite(c.output_min) || !math::is_finite(c.output_max) ||
      !(c.output_min < c.output_max)) {
    return ConfigError::kBadLimit;
  }
  return ConfigError::kOk;
}

ConfigError Pid::configure(const PidConfig& config) {
  const ConfigError error = validate(config);
  if (error != ConfigError::kOk) {
    return error;
  }
  config_ = config;
  configured_ = true;
  reset();
  return ConfigError::kOk;
}

Real Pid::update(Real error, Real error_rate, Real feedforward, Real dt_s) {
  const PidConfig& c = config_;
  const Real base = feedforward + c.kp * error + c.kd * error_rate;

  // Candidate integrator step; kept only if it does not drive the output further out.
  const Real candidate =
      math::clamp(state_.integral + c.ki * error * dt_s, -c.integral_limit, c.integral_limit);
  const Real candidate_out = base + candidate;
  const bool inside = candidate_out <= c.output_max && candidate_out >= c.output_min;
  const bool unwinding = (candidate_out > c.output_max && candidate < state_.integral) ||
                         (candidate_out < c.output_min && candidate > state_.integral);
  state_.integrating = inside || unwinding;
  if (state_.integrating) {
    state_.integral = candidate;
  }

  state_.output_unsat = base + state_.integral;
  state_.output = math::clamp(state_.output_unsat, c.output_min, c.output_max);
  state_.saturated = state_.output != state_.output_unsat;
  return state_.output;
}

}  // namespace auv::core::inline AUV_CORE_VARIANT::control
