// Course to heading through the measured crab angle (PAPER_NOTES section 4).
//
//   chi   = atan2(v_east, v_north)        course over ground
//   beta  = wrap(chi - psi)               crab (sideslip plus current) angle
//   psi_d = chi_d - beta_hat              heading that makes good the desired course
//
// beta_hat is beta through a first-order low-pass (time constant tau, 0 = none). Below a
// ground speed threshold the course is noise, so beta_hat is set to 0 (and the filter with
// it). beta_hat is also clamped to +-max_crab_rad so that a slow vehicle in a strong current
// is never told to point far away from its course. The rate of beta_hat is reported too:
// on a turn in a current the crab angle changes all the time, and the heading reference
// needs d(psi_d)/dt = d(chi_d)/dt - d(beta_hat)/dt as feedforward to follow it without lag.
// It is a difference of the filtered estimate, so it is smooth only with tau > 0.
//
// Sideslip apart (sideslip_apart): beta is the vehicle's own sideslip through the water,
// beta_s = atan2(v, u) (sideslip.hpp), plus what the current adds, beta_c = wrap(chi - psi -
// beta_s); beta_c is filtered with tau, beta_s with a shorter one (sideslip.hpp). Why: in a turn
// the sideslip moves with the yaw rate; filtered together with the current's part (tau = 1 s) it
// reaches psi_d late, a lagged positive feedback of the yaw rate that took the damping out of the
// heading loop (the baseline oscillated for minutes after a corner, issue 10). With little lag, psi
// + beta_s is the course through the water, which the heading loop then steers; the slow current
// part keeps its filter. The reported rate is beta_c's plus beta_s's: fed forward to the heading
// reference, the sideslip's rate keeps the reference from lagging it (without it the ringing came
// back: 4.1 m peak-to-peak after a corner).
#pragma once

#include <cstdint>

#include "firmware/core/guidance/sideslip.hpp"
#include "firmware/core/low_pass_gain.hpp"
#include "firmware/core/real.hpp"

namespace auv::core::inline AUV_CORE_VARIANT::guidance {

struct CrabConfig {
  bool enabled = true;                     ///< false: beta_hat = 0 (LOS steers the heading)
  Real min_ground_speed_mps = R(0.3);      ///< below this, beta_hat = 0
  Real filter_time_constant_s = R(1);      ///< tau >= 0, 0 = no filter
  Real max_crab_rad = R(0.5);              ///< |beta_hat| bound, in (0, pi/2]
  bool sideslip_apart = false;             ///< beta_s measured apart from beta_c
  Real sideslip_time_constant_s = R(0.5);  ///< of beta_s (and its rate), >= 0 (0: no filter)
};

enum class CrabConfigError : std::uint8_t {
  kOk = 0,
  kBadMinSpeed,              ///< threshold negative or not finite
  kBadTimeConstant,          ///< tau negative or not finite
  kBadMaxCrab,               ///< bound outside (0, pi/2]
  kBadSideslipTimeConstant,  ///< negative or not finite
};

[[nodiscard]] CrabConfigError validate(const CrabConfig& config);

struct CrabOutput {
  Real course_rad = R(0);         ///< chi over ground (0 at standstill)
  Real ground_speed_mps = R(0);   ///< horizontal speed over ground
  Real crab_measured_rad = R(0);  ///< beta before the filter (0 when slow)
  Real crab_rad = R(0);           ///< beta_hat
  Real crab_rate_rps = R(0);      ///< change of beta_hat over this step / dt (0 unless valid twice)
  bool valid = false;             ///< ground speed above the threshold
};

class CrabEstimator {
 public:
  /// Applies a configuration that `validate` accepts (else keeps the previous one).
  [[nodiscard]] CrabConfigError configure(const CrabConfig& config);

  /// Velocity over ground [m/s] (north, east), heading psi [rad], step dt [s] > 0; the
  /// velocity through the water (surge u, sway v [m/s]) is read only when split.
  CrabOutput update(Real ground_north_mps, Real ground_east_mps, Real heading_rad, Real dt_s,
                    Real surge_mps = R(0), Real sway_mps = R(0));

  void reset() {
    crab_rad_ = R(0);
    sideslip_.reset();
    was_valid_ = false;
  }

  [[nodiscard]] Real crab_rad() const { return crab_rad_; }  ///< split: the current's part

  [[nodiscard]] const CrabConfig& config() const { return config_; }

 private:
  CrabConfig config_{};
  Real crab_rad_ = R(0);  ///< filter state beta_hat (split: of beta_c)
  Sideslip sideslip_{};   ///< apart: beta_s
  LowPassGain gain_{};    ///< of filter_time_constant_s at this dt
  bool was_valid_ = false;
};

}  // namespace auv::core::inline AUV_CORE_VARIANT::guidance
