// The node's numbers in the core's build (issue 12): the wire's floats and integers as the
// core's Real (and LargeReal) and back. The float build writes each conversion exactly as
// the node always computed it (so its results do not change by a bit); the fixed build
// (AUV_CORE_FIXED) converts in integers only: a float by its IEEE bits, an integer count of
// a unit by one rounded division, a Q value to the nearest float by its bits. No floating
// point at run time, so that a node image on a core without an FPU links no soft-float
// helper (docs/fixed-point.md "The node in the fixed build").
#pragma once

#include <bit>
#include <cstdint>

#include "firmware/core/real.hpp"
#include "firmware/core/variant.hpp"
#include "firmware/protocol/integer_scaling.hpp"

#if defined(AUV_CORE_FIXED)
#include "firmware/core/fixed/q_convert.hpp"
#include "firmware/core/fixed/q_format.hpp"
#endif

namespace auv::node::inline AUV_CORE_VARIANT {

#if defined(AUV_CORE_FIXED)

namespace real_detail {

/// value / divisor in the format To, rounded to nearest, saturated. |value| 2^F < 2^62,
/// 0 < divisor < 2^32.
template <class To>
[[nodiscard]] constexpr To ratio(std::int64_t value, std::int64_t divisor) {
  // Shifted as a magnitude: a left shift of a negative number is not portable before C++20's
  // guarantees reach every compiler's warnings.
  const bool negative = value < 0;
  const std::uint64_t magnitude =
      negative ? 0u - static_cast<std::uint64_t>(value) : static_cast<std::uint64_t>(value);
  const auto shifted = static_cast<std::int64_t>(magnitude << To::kFractionBits);
  const std::int32_t raw = core::fixed::divide_rounded(negative ? -shifted : shifted, divisor);
  return To::from_raw(raw);
}

}  // namespace real_detail

/// A float of the wire (a parameter, a decoded signal) as the core's To.
template <class To = core::Real>
[[nodiscard]] constexpr To real_of(float x) {
  return core::fixed::from_float<To>(x);
}

/// A Q value as the nearest float (ties to even), from its bits: exact below 2^24 raw.
template <int kFrac>
[[nodiscard]] constexpr float float_of(core::fixed::Q<kFrac> q) {
  const std::int32_t raw = q.raw();
  if (raw == 0) {
    return 0.0f;
  }
  const bool negative = raw < 0;
  std::uint32_t magnitude =
      negative ? 0u - static_cast<std::uint32_t>(raw) : static_cast<std::uint32_t>(raw);
  int top = std::bit_width(magnitude) - 1;  // 2^top <= magnitude < 2^(top + 1)
  if (top > 23) {
    // Keep 24 significant bits, rounded to nearest, ties to even.
    const int drop = top - 23;
    const std::uint32_t half = 1u << (drop - 1);
    const std::uint32_t rest = magnitude & ((1u << drop) - 1u);
    magnitude >>= drop;
    if (rest > half || (rest == half && (magnitude & 1u) != 0)) {
      ++magnitude;
      if (magnitude == (1u << 24)) {
        magnitude >>= 1;
        ++top;
      }
    }
  } else {
    magnitude <<= 23 - top;
  }
  // value = magnitude 2^(top - 23) 2^-kFrac, normal for every int32 raw and kFrac <= 32.
  const auto exponent = static_cast<std::uint32_t>(top - kFrac + 127);
  const std::uint32_t bits =
      (negative ? 0x8000'0000u : 0u) | (exponent << 23) | (magnitude & 0x7F'FFFFu);
  return std::bit_cast<float>(bits);
}

/// A whole number as a float (exact below 2^24).
[[nodiscard]] constexpr float float_of_whole(std::int32_t n) {
  return float_of(core::fixed::Q<0>::from_raw(n));
}

/// Whole kilometres in metres (saturated beyond the Real's 32 km).
template <class To = core::Real>
[[nodiscard]] constexpr To kilometres_as_metres(std::int32_t km) {
  return To(std::int64_t{km} * 1000);
}

/// Whole centimetres, millimetres, microradians as the core's To.
template <class To = core::Real>
[[nodiscard]] constexpr To from_cm(std::int64_t cm) {
  return real_detail::ratio<To>(cm, 100);
}
template <class To = core::Real>
[[nodiscard]] constexpr To from_mm(std::int64_t mm) {
  return real_detail::ratio<To>(mm, 1000);
}
template <class To = core::Real>
[[nodiscard]] constexpr To from_micro(std::int64_t micro) {
  return real_detail::ratio<To>(micro, 1'000'000);
}

/// A core value in whole millimetres, rounded to nearest (ties away from zero).
template <int kFrac>
[[nodiscard]] constexpr std::int64_t to_mm(core::fixed::Q<kFrac> q) {
  const std::int64_t scaled = std::int64_t{q.raw()} * 1000;
  return core::fixed::round_shift(scaled, kFrac);
}

#else

template <class To = core::Real>
[[nodiscard]] constexpr float real_of(float x) {
  return x;
}

[[nodiscard]] constexpr float float_of(float x) {
  return x;
}

[[nodiscard]] constexpr float float_of_whole(std::int32_t n) {
  return static_cast<float>(n);
}

// The float build's expressions, as the node wrote them before the fixed build existed.
template <class To = core::Real>
[[nodiscard]] inline float kilometres_as_metres(std::int32_t km) {
  return static_cast<float>(km) * 1000.0f;
}
template <class To = core::Real>
[[nodiscard]] inline float from_cm(std::int64_t cm) {
  return static_cast<float>(cm) * 0.01f;
}
template <class To = core::Real>
[[nodiscard]] inline float from_mm(std::int64_t mm) {
  return static_cast<float>(mm) * 0.001f;
}
template <class To = core::Real>
[[nodiscard]] inline float from_micro(std::int64_t micro) {
  return static_cast<float>(micro) * 1e-6f;
}

[[nodiscard]] inline std::int64_t to_mm(float x) {
  return protocol::nearest_integer(x * 1000.0f);
}

#endif

}  // namespace auv::node::inline AUV_CORE_VARIANT
