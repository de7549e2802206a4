// The maths facade, fixed-point build (math.hpp with AUV_CORE_FIXED): the same names as
// math_float.hpp on the Q formats of real.hpp, from q_math.hpp. No floating point.
//
// Differences a law may notice (docs/fixed-point.md): every value is finite (is_finite is
// always true: there is no NaN or infinity, only saturation); kPi = round(pi 2^16) / 2^16.
#pragma once

#include <initializer_list>

#include "firmware/core/fixed/q_format.hpp"
#include "firmware/core/fixed/q_math.hpp"
#include "firmware/core/real.hpp"

namespace auv::core::inline AUV_CORE_VARIANT::math {

inline constexpr Real kPi = R(3.14159265358979323846);
inline constexpr Real kTwoPi = R(6.28318530717958647692);

// Out of line (math.cpp): one copy of each in the image, not one per call site.
Real sin(Real x);
Real cos(Real x);
Real atan(Real x);
Real atan2(Real y, Real x);
Real sqrt(Real x);
/// sqrt of a LargeReal quantity (rpm^2 up to 8e6) as a Real (rpm).
Real sqrt(LargeReal x);
/// sqrt of a FineReal quantity (|W|^2) as a Real (|W|).
Real sqrt(FineReal x);
Real exp(Real x);
Real hypot(Real a, Real b);

template <int kFrac>
constexpr fixed::Q<kFrac> abs(fixed::Q<kFrac> x) {
  return fixed::abs(x);
}
template <int kFrac>
constexpr bool is_finite(fixed::Q<kFrac> /*x*/) {
  return true;
}
template <int kFrac>
constexpr bool all_finite(std::initializer_list<fixed::Q<kFrac>> /*values*/) {
  return true;
}

using fixed::div;
using fixed::mul;

template <int kFrac>
constexpr fixed::Q<kFrac> min(fixed::Q<kFrac> a, fixed::Q<kFrac> b) {
  return a < b ? a : b;
}
template <int kFrac>
constexpr fixed::Q<kFrac> max(fixed::Q<kFrac> a, fixed::Q<kFrac> b) {
  return a > b ? a : b;
}
template <int kFrac>
constexpr fixed::Q<kFrac> clamp(fixed::Q<kFrac> x, fixed::Q<kFrac> lo, fixed::Q<kFrac> hi) {
  return x < lo ? lo : (x > hi ? hi : x);
}
constexpr Real square(Real x) {
  return x * x;
}

/// -1, 0 or +1.
constexpr Real sign(Real x) {
  return x > R(0) ? R(1) : (x < R(0) ? R(-1) : R(0));
}

/// Wraps an angle [rad] into (-pi, pi].
Real wrap_pi(Real angle_rad);

/// a / b, or `fallback` when |b| < `tiny` (the guarded division of the laws).
constexpr Real safe_div(Real a, Real b, Real tiny, Real fallback) {
  return (b > tiny || b < -tiny) ? a / b : fallback;
}

}  // namespace auv::core::inline AUV_CORE_VARIANT::math
