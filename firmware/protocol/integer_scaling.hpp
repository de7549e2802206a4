// Scaling between a float and a signal's raw steps in integers only (issue 12: no double
// at run time in a node image; the codec still scales in double, signal_codec.cpp, and
// moves onto these next). Every scaled signal of the table has a factor whose inverse is
// an integer N and an offset that is a whole number of steps (table_checks.cpp holds the
// table to it), so for a float x = M * 2^E:
//   raw = round_half_away(x * N) - offset * N   exactly, in int64 (M * N < 2^48);
//   x   = (raw + offset * N) / N                correctly rounded to the nearest float.
#pragma once

#include <cstdint>

#include "firmware/protocol/spec.hpp"

namespace auv::protocol {

/// A scaled signal's factor and offset as integers: steps per unit N = 1 / factor and the
/// offset in steps (offset * N). Exact when both are whole (within 1e-9 relative).
struct IntegerScale {
  std::int64_t steps_per_unit = 0;
  std::int64_t offset_steps = 0;
  bool exact = false;
};

[[nodiscard]] constexpr IntegerScale integer_scale(const Signal& s) {
  IntegerScale out;
  if (s.kind == SignalKind::Float32 || !(s.factor > 0.0) || s.factor > 1.0) {
    return out;
  }
  const double n = 1.0 / s.factor;
  const std::int64_t whole_n = round_to_int(n);
  const double offset_steps = s.offset * static_cast<double>(whole_n);
  const std::int64_t whole_offset = round_to_int(offset_steps);
  const auto near = [](double a, double b) {
    const double d = a > b ? a - b : b - a;
    return d <= 1e-9 * (a > 0.0 ? a : -a) + 1e-12;
  };
  out.steps_per_unit = whole_n;
  out.offset_steps = whole_offset;
  out.exact = whole_n > 0 && whole_n < (std::int64_t{1} << 24) &&
              near(n, static_cast<double>(whole_n)) &&
              near(offset_steps, static_cast<double>(whole_offset));
  return out;
}

/// round_half_away_from_zero(x * n), exactly. Contract: x finite, 0 < n < 2^24 and
/// |x * n| < 2^62.
[[nodiscard]] std::int64_t scaled_steps(float x, std::int64_t n);

/// steps / n, rounded to the nearest float (ties to even), exactly. Contract: 0 < n < 2^24
/// and |steps| < 2^40.
[[nodiscard]] float steps_to_float(std::int64_t steps, std::int64_t n);

}  // namespace auv::protocol
