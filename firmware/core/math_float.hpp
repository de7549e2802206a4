// The maths facade, float build (math.hpp): the C++ library on float.
#pragma once

#include <cmath>
#include <initializer_list>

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
/// Whether every value is finite, in one test at the end: x * 0 is 0 for a finite x and NaN
/// for an infinite or NaN one, and a NaN stays in the sum (IEEE arithmetic: the build has
/// no -ffast-math, which could fold x * 0 to 0).
inline bool all_finite(std::initializer_list<Real> values) {
  Real zero = R(0);
  for (const Real v : values) {
    zero += v * R(0);
  }
  return zero == R(0);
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

/// wrap_pi for an angle outside (-pi, pi] (math.cpp: one remainder).
Real wrap_pi_outside(Real angle_rad);

/// Wraps an angle [rad] into (-pi, pi]. Most angles are in range already: returned as they
/// are, inline (a remainder would round them; a call was ~80 instructions of a step).
inline Real wrap_pi(Real angle_rad) {
  if (angle_rad > -kPi && angle_rad <= kPi) {
    return angle_rad;
  }
  return wrap_pi_outside(angle_rad);
}

/// a / b, or `fallback` when |b| < `tiny` (the guarded division of the laws).
constexpr Real safe_div(Real a, Real b, Real tiny, Real fallback) {
  return (b > tiny || b < -tiny) ? a / b : fallback;
}

}  // namespace auv::core::inline AUV_CORE_VARIANT::math
