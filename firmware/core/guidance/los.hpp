// Line-of-sight guidance, paper Sec. 3.3.1, eq. 44, with integral LOS as an option.
//
//   LOS   chi_d = alpha + atan(-e_y / Delta)                                  (eq. 44)
//   ILOS  chi_d = alpha + atan(-(e_y + sigma y_int) / Delta)
//         dy_int/dt = Delta e_y / (Delta^2 + (e_y + sigma y_int)^2)
//
// Delta = n L is the look-ahead distance (n in [2, 5], L the vehicle length). The ILOS
// integral removes a steady cross-track error that a constant disturbance (an unmeasured
// crab angle) would leave; its rate falls off as the corrected error grows, and the state
// is clamped so that the course bias sigma y_int / Delta stays below tan(integral_limit_rad).
// The integral is reset when the path switches segment (the disturbance seen from a new
// direction is a different one).
#pragma once

#include <cstdint>

#include "firmware/core/real.hpp"

namespace auv::core::inline AUV_CORE_VARIANT::guidance {

inline constexpr Real kLookaheadFactorMin = R(2);  ///< paper: n = 2 ~ 5
inline constexpr Real kLookaheadFactorMax = R(5);

struct LosConfig {
  Real vehicle_length_m = R(5.3);    ///< L (NPS AUV II)
  Real lookahead_factor = R(2);      ///< n, Delta = n L
  bool integral_enabled = false;     ///< ILOS when true
  Real integral_gain = R(0.2);       ///< sigma > 0
  Real integral_limit_rad = R(0.5);  ///< max course bias of the integral, in (0, pi/2)
};

enum class LosConfigError : std::uint8_t {
  kOk = 0,
  kBadVehicleLength,    ///< L not > 0
  kBadLookaheadFactor,  ///< n outside [2, 5]
  kBadIntegralGain,     ///< sigma not > 0 while ILOS is enabled
  kBadIntegralLimit,    ///< limit outside (0, pi/2) while ILOS is enabled
};

[[nodiscard]] LosConfigError validate(const LosConfig& config);

struct LosOutput {
  Real course_desired_rad = R(0);  ///< chi_d, wrapped to (-pi, pi]
  Real course_offset_rad = R(0);   ///< chi_d - alpha = atan(-(e_y + sigma y_int) / Delta)
  Real integral_m = R(0);          ///< y_int after the update
};

class LosGuidance {
 public:
  LosGuidance() { derive(); }

  /// Applies a configuration that `validate` accepts (else keeps the previous one).
  [[nodiscard]] LosConfigError configure(const LosConfig& config);

  /// chi_d for path course `alpha_rad` and cross-track `cross_track_m` (e_y > 0 starboard);
  /// the ILOS state is then integrated over `dt_s` (forward Euler).
  LosOutput update(Real alpha_rad, Real cross_track_m, Real dt_s);

  void reset_integral() { integral_m_ = R(0); }
  void reset() { reset_integral(); }

  [[nodiscard]] Real lookahead_m() const { return lookahead_m_; }
  [[nodiscard]] Real integral_m() const { return integral_m_; }
  [[nodiscard]] Real integral_bound_m() const { return integral_bound_m_; }
  [[nodiscard]] const LosConfig& config() const { return config_; }

 private:
  void derive();

  LosConfig config_{};
  Real lookahead_m_ = R(0);
  Real integral_bound_m_ = R(0);
  Real integral_m_ = R(0);
};

}  // namespace auv::core::inline AUV_CORE_VARIANT::guidance
