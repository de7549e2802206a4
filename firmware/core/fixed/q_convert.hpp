// float32 <-> Q conversions for the boundary of the fixed-point core (boundary.hpp).
//
// from_float works on the IEEE-754 bit pattern with integer operations only, so that a
// target without an FPU converts sensor values without a soft-float helper, and the host
// and the target convert bit for bit alike: rounded to nearest (ties away from zero) from
// the exact binary value, saturated, NaN -> 0. to_float is for the host side only.
#pragma once

#include <bit>
#include <cstdint>

#include "firmware/core/fixed/q_format.hpp"

namespace auv::core::fixed {

/// The float's exact value in the format To, rounded to nearest, saturated; NaN gives 0.
template <class To>
[[nodiscard]] constexpr To from_float_bits(std::uint32_t bits) {
  const bool negative = (bits >> 31) != 0;
  const auto exponent = static_cast<int>((bits >> 23) & 0xFFu);
  const std::uint32_t fraction = bits & 0x7FFFFFu;
  if (exponent == 0xFF) {
    if (fraction != 0) {
      return To::from_raw(0);  // NaN
    }
    return To::from_raw(negative ? kMinRaw : kMaxRaw);  // infinity
  }
  // value = mantissa 2^(exponent - 150) (normal) or fraction 2^-149 (subnormal).
  const std::int64_t mantissa = exponent == 0 ? fraction : (fraction | 0x800000u);
  const int shift = (exponent == 0 ? 1 : exponent) - 150 + To::kFractionBits;
  const std::int32_t magnitude = rescale(mantissa, shift);
  return To::from_raw(negative ? -magnitude : magnitude);
}

template <class To>
[[nodiscard]] constexpr To from_float(float value) {
  return from_float_bits<To>(std::bit_cast<std::uint32_t>(value));
}

/// The value as the nearest float (host side).
template <int kFrac>
[[nodiscard]] inline float to_float(Q<kFrac> q) {
  return static_cast<float>(static_cast<double>(q.raw()) /
                            static_cast<double>(std::int64_t{1} << kFrac));
}

/// The exact value as a double (tests, host side).
template <int kFrac>
[[nodiscard]] inline double to_double(Q<kFrac> q) {
  return static_cast<double>(q.raw()) / static_cast<double>(std::int64_t{1} << kFrac);
}

}  // namespace auv::core::fixed
