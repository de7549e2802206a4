// Helpers shared by the control laws: RBF network configurations, checks of values, and
// the physical ranges every input is clamped to, so that any finite input (however large)
// keeps every intermediate finite: no inf - inf, no 0 * inf, no NaN.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "firmware/core/control/control_status.hpp"
#include "firmware/core/math.hpp"
#include "firmware/core/rbf_network.hpp"

namespace auv::core::inline AUV_CORE_VARIANT::control {

/// A grid network: centres evenly spaced over [lo, hi] per input, one width per input,
/// weights bounded by `weight_bound`, W0 = 0. When the grid does not match kNodes the
/// returned weight bound is 0, which `network_config_valid` rejects (errors as values).
template <std::size_t kInputs, std::size_t kNodes>
typename RbfNetwork<kInputs, kNodes>::Config make_grid_network(
    const std::array<Real, kInputs>& lo, const std::array<Real, kInputs>& hi,
    const std::array<std::size_t, kInputs>& counts, const std::array<Real, kInputs>& widths,
    Real weight_bound) {
  typename RbfNetwork<kInputs, kNodes>::Config c{};
  c.widths = widths;
  c.weight_bound =
      make_grid_centres<kInputs, kNodes>(lo, hi, counts, c.centres) ? weight_bound : R(0);
  for (std::size_t j = 0; j < kInputs; ++j) {
    c.grid_counts[j] = counts[j] <= kNodes ? static_cast<std::uint8_t>(counts[j]) : 0;
  }
  return c;
}

/// Widths finite and > 0, bound finite and > 0, centres and W0 finite.
template <std::size_t kInputs, std::size_t kNodes>
[[nodiscard]] bool network_config_valid(const typename RbfNetwork<kInputs, kNodes>::Config& c) {
  if (!(math::is_finite(c.weight_bound) && c.weight_bound > R(0))) {
    return false;
  }
  for (const Real w : c.widths) {
    if (!(math::is_finite(w) && w > R(0))) {
      return false;
    }
  }
  for (std::size_t i = 0; i < kNodes; ++i) {
    if (!math::is_finite(c.initial_weights[i])) {
      return false;
    }
    for (const Real x : c.centres[i]) {
      if (!math::is_finite(x)) {
        return false;
      }
    }
  }
  return true;
}

/// True when every value is finite.
template <std::size_t kCount>
[[nodiscard]] bool all_finite(const std::array<Real, kCount>& values) {
  for (const Real v : values) {
    if (!math::is_finite(v)) {
      return false;
    }
  }
  return true;
}

/// Generous physical ranges of the inputs (far outside anything the vehicle does).
inline constexpr Real kMaxSpeedMps = R(20);         ///< |u|, |v|, |u_d|
inline constexpr Real kMaxRateRps = R(10);          ///< |q|, |r|, reference rates
inline constexpr Real kMaxAccel = R(100);           ///< reference accelerations [m/s^2, rad/s^2]
inline constexpr Real kMaxDepthErrorM = R(10000);   ///< |z - z_d|
inline constexpr Real kMaxDepthRateMps = R(100);    ///< |dz_d/dt|
inline constexpr Real kMaxPitchOffsetRad = R(0.5);  ///< |pitch offset| (ALOS's bound is 0.2)
inline constexpr Real kMaxFinRad = R(1.6);          ///< |fin angle| (a fin turned across the flow)

/// x clamped to [-bound, bound].
[[nodiscard]] constexpr Real limit(Real x, Real bound) {
  return math::clamp(x, -bound, bound);
}

/// Finite and >= 0 (any of Real, SmallReal, LargeReal).
template <class T>
[[nodiscard]] bool non_negative(T x) {
  return math::is_finite(x) && x >= T{};
}
/// Finite and > 0 (any of Real, SmallReal, LargeReal).
template <class T>
[[nodiscard]] bool positive(T x) {
  return math::is_finite(x) && x > T{};
}
/// A usable control period: finite and > 0.
[[nodiscard]] inline bool valid_step(Real dt_s) {
  return positive(dt_s);
}
/// What an update must return before computing anything: kNotConfigured, then
/// kInvalidTimeStep (dt not finite or not > 0), then kInvalidInput (an input not finite);
/// kOk when it may go on. Every law starts with it.
template <std::size_t kCount>
[[nodiscard]] ControlStatus precheck(bool configured, Real dt_s,
                                     const std::array<Real, kCount>& inputs) {
  if (!configured) {
    return ControlStatus::kNotConfigured;
  }
  if (!valid_step(dt_s)) {
    return ControlStatus::kInvalidTimeStep;
  }
  return all_finite<kCount>(inputs) ? ControlStatus::kOk : ControlStatus::kInvalidInput;
}

/// The previous output with a new status: what a law returns when precheck() fails.
template <class Output>
[[nodiscard]] Output held(Output previous, ControlStatus status) {
  previous.status = status;
  return previous;
}

/// Gain factor while an actuator saturates: in [0, 1].
[[nodiscard]] inline bool valid_scale(Real s) {
  return non_negative(s) && s <= R(1);
}

}  // namespace auv::core::inline AUV_CORE_VARIANT::control
