// Sideslip through the water, filtered, and its rate.
#include "firmware/core/guidance/sideslip.hpp"

#include "firmware/core/math.hpp"

namespace auv::core::inline AUV_CORE_VARIANT::guidance {

namespace m = auv::core::math;

SideslipOutput Sideslip::update(Real surge_mps, Real sway_mps, Real bound_rad, Real tau_s,
                                Real dt_s) {
  SideslipOutput out;
  const Real measured_rad =
      surge_mps > R(0) ? m::clamp(m::atan2(sway_mps, surge_mps), -bound_rad, bound_rad) : R(0);
  if (!valid_ || !(dt_s > R(0))) {
    angle_rad_ = measured_rad;
    valid_ = true;
    out.angle_rad = measured_rad;
    return out;
  }
  // Exact discretisation of tau dx/dt + x = measured for a held input.
  const Real gain = gain_(tau_s, dt_s);
  const Real step_rad = gain * (measured_rad - angle_rad_);
  angle_rad_ += step_rad;
  out.angle_rad = angle_rad_;
  out.rate_rps = step_rad / dt_s;
  return out;
}

}  // namespace auv::core::inline AUV_CORE_VARIANT::guidance
