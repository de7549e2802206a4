// The node's microsecond times as float seconds for the core and the monitors, in integers
// only (issue 12: no double arithmetic in a node image): the float nearest to us / 10^6.
#pragma once

#include <cstdint>

#include "firmware/core/variant.hpp"
#include "firmware/node/node_real.hpp"
#include "firmware/protocol/integer_scaling.hpp"

namespace auv::node::inline AUV_CORE_VARIANT {

inline constexpr std::int64_t kMicrosecondsPerSecond = 1'000'000;

/// The float nearest to us / 10^6 (the float build's; the fixed-point core's boundary
/// takes it too). Contract: |microseconds| < 2^62 (146,000 years; hal::Micros is signed).
[[nodiscard]] inline float seconds_of(std::int64_t microseconds) {
  return protocol::steps_to_float(microseconds, kMicrosecondsPerSecond);
}

/// In the core's To: the float above in the float build, the nearest Q in the fixed one
/// (LargeReal holds 97 days, Real 9.1 h and then saturates, as the boundary's Real does).
template <class To>
[[nodiscard]] inline auto seconds_of(std::int64_t microseconds) {
#if defined(AUV_CORE_FIXED)
  return from_micro<To>(microseconds);
#else
  return seconds_of(microseconds);
#endif
}

}  // namespace auv::node::inline AUV_CORE_VARIANT
