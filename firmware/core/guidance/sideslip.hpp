// The vehicle's sideslip through the water, beta_s = atan2(v, u), lightly filtered, and its
// rate for the heading reference's feedforward.
//
// A short time constant (0.5 s) on both: the sideslip moves with the yaw rate, and filtered
// with the current's part (1 s) it reached psi_d too late and rang the heading loop after
// corners (crab_compensation.hpp); unfiltered, its rate is a difference of measurements, and
// nav-grade sway noise (1 cm/s) alone made +-0.08 rad/s of it per tick, as much as the heading
// reference's whole rate limit (the ANN's rudder then saturated 54 % of the time on the
// spiral). Measured choices (path types without current / nav-grade / MEMS-grade, ann and
// pid): docs/autopilot.md "Guidance".
#pragma once

#include "firmware/core/low_pass_gain.hpp"
#include "firmware/core/real.hpp"

namespace auv::core::inline AUV_CORE_VARIANT::guidance {

struct SideslipOutput {
  Real angle_rad = R(0);  ///< beta_s filtered, within +-bound (measured 0 when u <= 0)
  Real rate_rps = R(0);   ///< its rate (0 on the first update after a reset)
};

class Sideslip {
 public:
  /// One step: surge u and sway v through the water [m/s]; |beta_s| <= bound_rad; a first
  /// order filter of time constant tau_s (>= 0, 0 = none), started at the first measurement;
  /// dt_s > 0.
  SideslipOutput update(Real surge_mps, Real sway_mps, Real bound_rad, Real tau_s, Real dt_s);

  void reset() {
    angle_rad_ = R(0);
    valid_ = false;
  }

 private:
  Real angle_rad_ = R(0);
  LowPassGain gain_{};  ///< of tau at this dt
  bool valid_ = false;
};

}  // namespace auv::core::inline AUV_CORE_VARIANT::guidance
