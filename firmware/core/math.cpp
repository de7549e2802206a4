// Maths facade: out-of-line helpers.
#include "firmware/core/math.hpp"

namespace auv::core::inline AUV_CORE_VARIANT::math {

#if defined(AUV_CORE_FIXED)

Real sin(Real x) {
  return fixed::sin(x);
}
Real cos(Real x) {
  return fixed::cos(x);
}
Real atan(Real x) {
  return fixed::atan(x);
}
Real atan2(Real y, Real x) {
  return fixed::atan2(y, x);
}
Real sqrt(Real x) {
  return fixed::sqrt(x);
}
Real sqrt(LargeReal x) {
  return fixed::sqrt_to<Real::kFractionBits>(x);
}
Real sqrt(FineReal x) {
  return fixed::sqrt_to<Real::kFractionBits>(x);
}
Real exp(Real x) {
  return fixed::exp(x);
}
Real hypot(Real a, Real b) {
  return fixed::hypot(a, b);
}
Real wrap_pi(Real angle_rad) {
  return fixed::wrap_pi(angle_rad);
}

#else

Real wrap_pi_outside(Real angle_rad) {
  // One remainder instead of loops: bounded time for any finite input.
  Real wrapped = std::fmod(angle_rad + kPi, kTwoPi);
  if (wrapped <= R(0)) {
    wrapped += kTwoPi;
  }
  return wrapped - kPi;
}

#endif

}  // namespace auv::core::inline AUV_CORE_VARIANT::math
