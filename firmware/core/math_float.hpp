// The maths facade, float build (math.hpp): the C++ library on float.
#pragma once

#include <cmath>

#include "firmware/core/real.hpp"

namespace auv::core::inline AUV_CORE_VARIANT::math {

inline constexpr Real kPi = R(3.14159265358979323846);
inline constexpr Real kTwoPi = R(6.28318530717958647692);

inline Real sin(Real x) {
  return std::sin(x);
}
inline Real cos(Real x) {
  return std::cos(x);
}
inline Real atan(Real x) {
  return std::atan(x);
}
inline Real atan2(Real y, Real x) {
  return std::atan2(y, x);
}
inline Real sqrt(Real x) {
  return std::sqrt(x);
}
inline Real exp(Real x) {
  return std::exp(x);
}
inline Real abs(Real x) {
  return std::fabs(x);
}
inline bool is_finite(Real x) {
  return std::isfinite(x);
}

/// sqrt(a^2 + b^2), computed exactly so (not std::hypot): the float results stay those of
/// sqrt(square(a) + square(b)). The fixed-point build forms the squares in 64 bits.
inline Real hypot(Real a, Real b) {
  return std::sqrt(a * a + b * b);
}

/// a * b and a / b for a result of another kind (SmallReal, LargeReal): in float the plain
/// operation; the fixed-point build rounds the 64-bit intermediate into the format `To`.
template <class To>
constexpr To mul(Real a, Real b) {
  return a * b;
}
template <class To>
constexpr To div(Real a, Real b) {
  return a / b;
}

constexpr Real min(Real a, Real b) {
  return a < b ? a : b;
}
constexpr Real max(Real a, Real b) {
  return a > b ? a : b;
}
constexpr Real clamp(Real x, Real lo, Real hi) {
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
