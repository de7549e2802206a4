// Maths facade: out-of-line helpers.
#include "firmware/core/math.hpp"

namespace auv::core::inline AUV_CORE_VARIANT::math {

#if !defined(AUV_CORE_FIXED)

Real wrap_pi(Real angle_rad) {
  // One remainder instead of loops: bounded time for any finite input.
  Real wrapped = std::fmod(angle_rad + kPi, kTwoPi);
  if (wrapped <= R(0)) {
    wrapped += kTwoPi;
  }
  return wrapped - kPi;
}

#endif

}  // namespace auv::core::inline AUV_CORE_VARIANT::math
