// Scaling between a float and a signal's raw steps in integers only (issue 12: no double
// at run time in a node image; signal_codec.cpp scales with these). Every scaled signal of
// the table has a factor whose inverse is an integer N and an offset that is a whole
// number K of steps (table_checks.cpp holds the table to it), so for a float x = M * 2^E:
//   raw = round_half_away(x * N - K)   exactly, in int64 (M * N < 2^48);
//   x   = (raw + K) / N                correctly rounded to the nearest float.
#pragma once

#include <cstdint>

#include "firmware/protocol/spec.hpp"

namespace auv::protocol {

/// round_half_away_from_zero(x * n - offset_steps), exactly: the nearest step of a signal
/// whose raw 0 is offset_steps / n (ties away from zero in steps, as the double codec
/// rounded). Contract: 0 < n < 2^24, |x| < 2^(60 - bit_width(n)) (so |x * n| < 2^60; x
/// finite), |offset_steps| < 2^40.
[[nodiscard]] std::int64_t scaled_steps(float x, std::int64_t n, std::int64_t offset_steps = 0);

/// steps / n, rounded to the nearest float (ties to even), exactly. Contract: 0 < n < 2^24
/// and |steps| < 2^62.
[[nodiscard]] float steps_to_float(std::int64_t steps, std::int64_t n);

/// The integer nearest to x, halves away from zero: std::llround without libgcc's float to
/// int64 conversion, which computes in double. Contract: |x| < 2^59.
[[nodiscard]] inline std::int64_t nearest_integer(float x) {
  return scaled_steps(x, 1);
}

}  // namespace auv::protocol
