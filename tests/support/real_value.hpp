// The core's numbers in tests that build against either build of the core: `value` reads
// one as a double (a float, or a Q format's exact value), `real<T>` makes one from a double
// at run time (the fixed build's literals R() are compile time only).
#pragma once

#include <type_traits>

#include "firmware/core/real.hpp"
#if defined(AUV_CORE_FIXED)
#include "firmware/core/fixed/q_convert.hpp"
#endif

namespace auv::test {

template <class T>
requires std::is_arithmetic_v<T>
[[nodiscard]] constexpr double value(T x) {
  return static_cast<double>(x);
}

#if defined(AUV_CORE_FIXED)
template <int kFrac>
[[nodiscard]] double value(core::fixed::Q<kFrac> q) {
  return core::fixed::to_double(q);
}

template <class T = core::Real>
[[nodiscard]] constexpr T real(double x) {
  return T::from_double(x);
}
#else
template <class T = core::Real>
[[nodiscard]] constexpr T real(double x) {
  return static_cast<T>(x);
}
#endif

/// A core value as the nearest float (what the wire's float fields take).
template <class T>
[[nodiscard]] float wire(T x) {
  return static_cast<float>(value(x));
}

}  // namespace auv::test
