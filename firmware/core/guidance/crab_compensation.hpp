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
#pragma once

#include <cstdint>

#include "firmware/core/real.hpp"

namespace auv::core::inline AUV_CORE_VARIANT::guidance {

struct CrabConfig {
  bool enabled = true;                 ///< false: beta_hat = 0 (LOS steers the heading)
  Real min_ground_speed_mps = R(0.3);  ///< below this, beta_hat = 0
  Real filter_time_constant_s = R(1);  ///< tau >= 0, 0 = no filter
  Real max_crab_rad = R(0.5);          ///< |beta_hat| bound, in (0, pi/2]
};

enum class CrabConfigError : std::uint8_t {
  kOk = 0,
  kBadMinSpeed,      ///< threshold negative or not finite
  kBadTimeConstant,  ///< tau negative or not finite
  kBadMaxCrab,       ///< bound outside (0, pi/2]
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

  /// Velocity over ground [m/s] (north, east), heading psi [rad], step dt [s] > 0.
  CrabOutput update(Real ground_north_mps, Real ground_east_mps, Real heading_rad, Real dt_s);

  void reset() {
    crab_rad_ = R(0);
    was_valid_ = false;
  }

  [[nodiscard]] Real crab_rad() const { return crab_rad_; }
  [[nodiscard]] const CrabConfig& config() const { return config_; }

 private:
  CrabConfig config_{};
  Real crab_rad_ = R(0);  ///< filter state beta_hat
  bool was_valid_ = false;
};

}  // namespace auv::core::inline AUV_CORE_VARIANT::guidance
