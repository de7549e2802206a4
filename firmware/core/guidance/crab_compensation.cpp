// Crab-angle estimate from the velocity over ground.
#include "firmware/core/guidance/crab_compensation.hpp"

#include "firmware/core/math.hpp"

namespace auv::core::inline AUV_CORE_VARIANT::guidance {

namespace m = auv::core::math;

CrabConfigError validate(const CrabConfig& config) {
  if (!(config.min_ground_speed_mps >= R(0)) || !m::is_finite(config.min_ground_speed_mps)) {
    return CrabConfigError::kBadMinSpeed;
  }
  if (!(config.filter_time_constant_s >= R(0)) || !m::is_finite(config.filter_time_constant_s)) {
    return CrabConfigError::kBadTimeConstant;
  }
  if (!(config.max_crab_rad > R(0) && config.max_crab_rad <= R(0.5) * m::kPi)) {
    return CrabConfigError::kBadMaxCrab;
  }
  if (!(config.sideslip_time_constant_s >= R(0)) ||
      !m::is_finite(config.sideslip_time_constant_s)) {
    return CrabConfigError::kBadSideslipTimeConstant;
  }
  return CrabConfigError::kOk;
}

CrabConfigError CrabEstimator::configure(const CrabConfig& config) {
  const CrabConfigError error = validate(config);
  if (error == CrabConfigError::kOk) {
    config_ = config;
    reset();
  }
  return error;
}

CrabOutput CrabEstimator::update(Real ground_north_mps, Real ground_east_mps, Real heading_rad,
                                 Real dt_s, Real surge_mps, Real sway_mps) {
  CrabOutput out;
  out.ground_speed_mps = m::hypot(ground_north_mps, ground_east_mps);
  out.valid = config_.enabled && out.ground_speed_mps >= config_.min_ground_speed_mps &&
              out.ground_speed_mps > R(0);
  if (out.ground_speed_mps > R(0)) {
    out.course_rad = m::atan2(ground_east_mps, ground_north_mps);
  }
  if (!out.valid) {
    crab_rad_ = R(0);
    sideslip_.reset();
    out.crab_rad = R(0);
    was_valid_ = false;
    return out;
  }

  out.crab_measured_rad = m::wrap_pi(out.course_rad - heading_rad);
  const Real bound = config_.max_crab_rad;
  // Exact discretisation of tau d(beta_hat)/dt + beta_hat = beta for a held input.
  const Real gain = gain_(config_.filter_time_constant_s, dt_s);
  Real step_rad = R(0);
  if (config_.sideslip_apart) {
    // The sideslip through the water as measured, the current's part filtered.
    const SideslipOutput sideslip =
        sideslip_.update(surge_mps, sway_mps, bound, config_.sideslip_time_constant_s, dt_s);
    const Real current_rad =
        m::clamp(m::wrap_pi(out.crab_measured_rad - sideslip.angle_rad), -bound, bound);
    const Real current_step = gain * (current_rad - crab_rad_);
    crab_rad_ += current_step;
    out.crab_rad = m::clamp(crab_rad_ + sideslip.angle_rad, -bound, bound);
    step_rad = current_step + sideslip.rate_rps * dt_s;
  } else {
    const Real target_rad = m::clamp(out.crab_measured_rad, -bound, bound);
    // |beta_hat| and |target| are < pi/2, so their plain difference is already the short way.
    step_rad = gain * (target_rad - crab_rad_);
    crab_rad_ += step_rad;
    out.crab_rad = crab_rad_;
  }
  // The first valid step jumps from the guard's 0: no rate for that one.
  out.crab_rate_rps = (was_valid_ && dt_s > R(0)) ? step_rad / dt_s : R(0);
  was_valid_ = true;
  return out;
}

}  // namespace auv::core::inline AUV_CORE_VARIANT::guidance
