// The node's microsecond times as float seconds for the core and the monitors, in integers
// only (issue 12: no double arithmetic in a node image): the float nearest to us / 10^6.
#pragma once

#include <cstdint>

#include "firmware/core/variant.hpp"
#include "firmware/protocol/integer_scaling.hpp"

namespace auv::node::inline AUV_CORE_VARIANT {

inline constexpr std::int64_t kMicrosecondsPerSecond = 1'000'000;

/// Contract: |microseconds| < 2^62 (146,000 years; hal::Micros is signed).
[[nodiscard]] inline float seconds_of(std::int64_t microseconds) {
  return protocol::steps_to_float(microseconds, kMicrosecondsPerSecond);
}

}  // namespace auv::node::inline AUV_CORE_VARIANT
