// Comparisons of floats by their IEEE-754 bit patterns, in integers only (issue 12: a node
// on a core without an FPU compares the wire's floats, parameters and limits without a
// soft-float helper). Each answers exactly what the float comparison would: NaN is
// unordered (every comparison with it is false), -0 equals +0, infinities order at the ends.
#pragma once

#include <bit>
#include <cstdint>

namespace auv::protocol {

[[nodiscard]] constexpr bool is_nan(float x) {
  return (std::bit_cast<std::uint32_t>(x) & 0x7FFF'FFFFu) > 0x7F80'0000u;
}

/// Neither NaN nor an infinity.
[[nodiscard]] constexpr bool is_finite_float(float x) {
  return (std::bit_cast<std::uint32_t>(x) & 0x7FFF'FFFFu) < 0x7F80'0000u;
}

/// A key whose integer order is the floats' order (for x not NaN): sign-magnitude to two's
/// complement, so that -0 and +0 share the key 0.
[[nodiscard]] constexpr std::int32_t order_key(float x) {
  const std::uint32_t bits = std::bit_cast<std::uint32_t>(x);
  const auto magnitude = static_cast<std::int32_t>(bits & 0x7FFF'FFFFu);
  return (bits >> 31) != 0 ? -magnitude : magnitude;
}

[[nodiscard]] constexpr bool float_less(float a, float b) {
  return !is_nan(a) && !is_nan(b) && order_key(a) < order_key(b);
}

[[nodiscard]] constexpr bool float_less_equal(float a, float b) {
  return !is_nan(a) && !is_nan(b) && order_key(a) <= order_key(b);
}

[[nodiscard]] constexpr bool float_equal(float a, float b) {
  return !is_nan(a) && !is_nan(b) && order_key(a) == order_key(b);
}

}  // namespace auv::protocol
