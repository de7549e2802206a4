// Line-of-sight guidance (eq. 44) and integral LOS.
#include "firmware/core/guidance/los.hpp"

#include "firmware/core/math.hpp"

namespace auv::core::inline AUV_CORE_VARIANT::guidance {

namespace m = auv::core::math;

LosConfigError validate(const LosConfig& config) {
  if (!(config.vehicle_length_m > R(0)) || !m::is_finite(config.vehicle_length_m)) {
    return LosConfigError::kBadVehicleLength;
  }
  if (!(config.lookahead_factor >= kLookaheadFactorMin &&
        config.lookahead_factor <= kLookaheadFactorMax)) {
    return LosConfigError::kBadLookaheadFactor;
  }
  if (config.integral_enabled) {
    if (!(config.integral_gain > R(0)) || !m::is_finite(config.integral_gain)) {
      return LosConfigError::kBadIntegralGain;
    }
    if (!(config.integral_limit_rad > R(0) && config.integral_limit_rad < R(0.5) * m::kPi)) {
      return LosConfigError::kBadIntegralLimit;
    }
  }
  return LosConfigError::kOk;
}

LosConfigError LosGuidance::configure(const LosConfig& config) {
  const LosConfigError error = validate(config);
  if (error == LosConfigError::kOk) {
    config_ = config;
    derive();
    reset();
  }
  return error;
}

void LosGuidance::derive() {
  lookahead_m_ = config_.lookahead_factor * config_.vehicle_length_m;
  if (config_.integral_enabled) {
    // |sigma y_int| <= Delta tan(limit): the integral alone biases the course by <= limit.
    const Real tan_limit = m::sin(config_.integral_limit_rad) / m::cos(config_.integral_limit_rad);
    integral_bound_m_ = lookahead_m_ * tan_limit / config_.integral_gain;
  } else {
    integral_bound_m_ = R(0);
  }
}

LosOutput LosGuidance::update(Real alpha_rad, Real cross_track_m, Real dt_s) {
  const Real delta_m = lookahead_m_;
  const Real sigma = config_.integral_enabled ? config_.integral_gain : R(0);
  const Real corrected_m = cross_track_m + sigma * integral_m_;

  LosOutput out;
  out.course_offset_rad = m::atan(-corrected_m / delta_m);  // eq. 44
  out.course_desired_rad = m::wrap_pi(alpha_rad + out.course_offset_rad);

  if (config_.integral_enabled && dt_s > R(0)) {
    const Real rate_mps = delta_m * cross_track_m / (m::square(delta_m) + m::square(corrected_m));
    integral_m_ = m::clamp(integral_m_ + rate_mps * dt_s, -integral_bound_m_, integral_bound_m_);
  }
  out.integral_m = integral_m_;
  return out;
}

}  // namespace auv::core::inline AUV_CORE_VARIANT::guidance
