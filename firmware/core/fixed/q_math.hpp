// The maths the laws need, on Q-format numbers (q_format.hpp): exp, sin, cos, atan, atan2,
// sqrt, hypot, the angle wrap. Integer only: 64-bit intermediates, the kernels of
// q_math_kernels.hpp in Q.30, one final rounding to nearest, saturation instead of overflow.
//
// Accuracy against the exact function of the (already quantised) input, for any format
// with 8..24 fraction bits: within 1/2 LSB plus a few 2^-30 (tests/fixed states the worst
// error measured for Q15.16). Out-of-range results saturate (exp of a large x), never wrap.
#pragma once

#include <cstdint>

#include "firmware/core/fixed/q_format.hpp"
#include "firmware/core/fixed/q_math_kernels.hpp"

namespace auv::core::fixed {

template <int kFrac>
[[nodiscard]] constexpr Q<kFrac> abs(Q<kFrac> x) {
  return x.raw() < 0 ? -x : x;
}

/// e^x; saturates above ln(max), 0 where e^x is below half an LSB.
template <int kFrac>
[[nodiscard]] Q<kFrac> exp(Q<kFrac> x) {
  static_assert(kFrac <= 24, "x log2(e) must stay inside 64 bits");
  // e^x = 2^(x log2 e) = 2^k 2^f. Outside +-32 every format here saturates or rounds to
  // zero, and the clamp keeps |x log2 e| below 2^(kFrac + 38).
  constexpr std::int64_t kLimit = std::int64_t{32} << kFrac;
  const std::int64_t x_raw = x.raw() > kLimit ? kLimit : (x.raw() < -kLimit ? -kLimit : x.raw());
  const std::int64_t t = x_raw * detail::kLog2eQ32;  // Q(kFrac + 32)
  const std::int64_t k = t >> (kFrac + 32);          // floor
  const auto f_q32 =
      static_cast<std::uint32_t>((t - k * (std::int64_t{1} << (kFrac + 32))) >> kFrac);
  const std::uint32_t mantissa_q30 = detail::exp2_fraction_q30(f_q32);
  return Q<kFrac>::from_raw(rescale(mantissa_q30, static_cast<int>(k) + kFrac - 30));
}

/// sin and cos of one angle [rad] (one range reduction for both).
template <int kFrac>
struct SinCosQ {
  Q<kFrac> sin;
  Q<kFrac> cos;
};

template <int kFrac>
[[nodiscard]] SinCosQ<kFrac> sincos(Q<kFrac> x) {
  static_assert(kFrac <= 30, "the reduction works in Q(kFrac + 32)");
  // x 2/pi = n + f, n the nearest quarter turn, |f| <= 1/2; r = f pi/2 in [-pi/4, pi/4].
  const std::int64_t t = std::int64_t{x.raw()} * detail::kTwoOverPiQ32;  // < 2^62.4
  constexpr std::int64_t kQuarter = std::int64_t{1} << (kFrac + 32);
  const std::int64_t n = (t + kQuarter / 2) >> (kFrac + 32);
  const std::int64_t f_q32 = (t - n * kQuarter) >> kFrac;  // [-2^31, 2^31]
  const auto r_q30 = static_cast<std::int32_t>(round_shift(f_q32 * detail::kHalfPiQ30, 32));
  const detail::SinCos sc = detail::sincos_q30(r_q30);
  const std::int64_t s = sc.sin_q30;
  const std::int64_t c = sc.cos_q30;
  std::int64_t sin_q30 = 0;
  std::int64_t cos_q30 = 0;
  switch (n & 3) {  // n mod 4, also for n < 0 (two's complement)
    case 0:
      sin_q30 = s;
      cos_q30 = c;
      break;
    case 1:
      sin_q30 = c;
      cos_q30 = -s;
      break;
    case 2:
      sin_q30 = -s;
      cos_q30 = -c;
      break;
    default:
      sin_q30 = -c;
      cos_q30 = s;
      break;
  }
  return {Q<kFrac>::from_raw(rescale(sin_q30, kFrac - 30)),
          Q<kFrac>::from_raw(rescale(cos_q30, kFrac - 30))};
}

template <int kFrac>
[[nodiscard]] Q<kFrac> sin(Q<kFrac> x) {
  return sincos(x).sin;
}

template <int kFrac>
[[nodiscard]] Q<kFrac> cos(Q<kFrac> x) {
  return sincos(x).cos;
}

/// atan(x) in [-pi/2, pi/2].
template <int kFrac>
[[nodiscard]] Q<kFrac> atan(Q<kFrac> x) {
  static_assert(kFrac <= 30, "|x| <= 1 is scaled up to Q.30");
  const std::int64_t a = x.raw() < 0 ? -std::int64_t{x.raw()} : std::int64_t{x.raw()};
  constexpr std::int64_t kOne = std::int64_t{1} << kFrac;
  std::int64_t angle_q30 = 0;
  if (a <= kOne) {
    angle_q30 = detail::atan_unit_q30(a << (30 - kFrac));
  } else {
    // atan(x) = pi/2 - atan(1/x) for x > 1.
    angle_q30 = detail::kHalfPiQ30 - detail::atan_unit_q30(divide_rounded(kOne << 30, a));
  }
  return Q<kFrac>::from_raw(rescale(x.raw() < 0 ? -angle_q30 : angle_q30, kFrac - 30));
}

/// atan2(y, x) in [-pi, pi]: pi for y = 0, x < 0 (there is no -0); 0 for (0, 0).
template <int kFrac>
[[nodiscard]] Q<kFrac> atan2(Q<kFrac> y, Q<kFrac> x) {
  const std::int64_t ay = y.raw() < 0 ? -std::int64_t{y.raw()} : std::int64_t{y.raw()};
  const std::int64_t ax = x.raw() < 0 ? -std::int64_t{x.raw()} : std::int64_t{x.raw()};
  if (ay == 0 && ax == 0) {
    return Q<kFrac>::from_raw(0);
  }
  // The ratio of the smaller to the larger magnitude, in Q.30 (<= 1): one 64-bit division.
  std::int64_t angle_q30 = 0;
  if (ay <= ax) {
    angle_q30 = detail::atan_unit_q30(divide_rounded(ay << 30, ax));
  } else {
    angle_q30 = detail::kHalfPiQ30 - detail::atan_unit_q30(divide_rounded(ax << 30, ay));
  }
  if (x.raw() < 0) {
    angle_q30 = detail::kPiQ30 - angle_q30;
  }
  if (y.raw() < 0) {
    angle_q30 = -angle_q30;
  }
  return Q<kFrac>::from_raw(rescale(angle_q30, kFrac - 30));
}

/// sqrt(x) in the format kTo, rounded to nearest; 0 for x <= 0.
template <int kTo, int kFrom>
[[nodiscard]] Q<kTo> sqrt_to(Q<kFrom> x) {
  // sqrt(raw 2^-kFrom) 2^kTo = sqrt(raw 2^(2 kTo - kFrom)).
  constexpr int kShift = 2 * kTo - kFrom;
  static_assert(kShift >= 0 && kShift <= 32, "the radicand must stay inside 64 bits");
  if (x.raw() <= 0) {
    return Q<kTo>::from_raw(0);
  }
  const std::uint64_t root = detail::isqrt_rounded(static_cast<std::uint64_t>(x.raw()) << kShift);
  return Q<kTo>::from_raw(saturate(static_cast<std::int64_t>(root)));
}

template <int kFrac>
[[nodiscard]] Q<kFrac> sqrt(Q<kFrac> x) {
  return sqrt_to<kFrac>(x);
}

/// sqrt(a^2 + b^2) without forming a^2 in the format (it would overflow beyond sqrt(max)).
template <int kFrac>
[[nodiscard]] Q<kFrac> hypot(Q<kFrac> a, Q<kFrac> b) {
  const auto ua = static_cast<std::uint64_t>(a.raw() < 0 ? -std::int64_t{a.raw()} : a.raw());
  const auto ub = static_cast<std::uint64_t>(b.raw() < 0 ? -std::int64_t{b.raw()} : b.raw());
  const std::uint64_t root = detail::isqrt_rounded(ua * ua + ub * ub);  // < 2^63
  return Q<kFrac>::from_raw(saturate(static_cast<std::int64_t>(root)));
}

/// The angle wrapped into (-pi, pi] (pi: round(pi 2^kFrac) raw, the facade's kPi), the float
/// facade's algorithm: fmod(x + pi, 2 pi), moved into (0, 2 pi], minus pi. The remainder is
/// taken against 2 pi to 2^-(kFrac + 30), so a large angle keeps its accuracy, and without a
/// division: the turn count comes from a product with 1/(2 pi), corrected by one turn.
template <int kFrac>
[[nodiscard]] constexpr Q<kFrac> wrap_pi(Q<kFrac> x) {
  static_assert(kFrac <= 30, "2 pi is held in Q(kFrac + 30)");
  constexpr int kExtra = 30;
  constexpr auto kPeriod =
      static_cast<std::int64_t>(round_shift_unsigned(detail::kTwoPiQ61, 61 - kFrac - kExtra));
  constexpr auto kPiRaw = static_cast<std::int64_t>(
      round_shift_unsigned(detail::kTwoPiQ61, 61 - kFrac + 1));  // round(pi 2^kFrac)
  const std::int64_t shifted = std::int64_t{x.raw()} + kPiRaw;   // |.| < 2^31.01
  const std::int64_t turns = (shifted * detail::kInverseTwoPiQ32) >> (kFrac + 32);  // floor
  std::int64_t w = shifted * (std::int64_t{1} << kExtra) - turns * kPeriod;
  if (w < 0) {
    w += kPeriod;
  } else if (w >= kPeriod) {
    w -= kPeriod;
  }
  if (w == 0) {
    w = kPeriod;  // (0, 2 pi], as the float facade
  }
  std::int64_t r = round_shift(w, kExtra) - kPiRaw;
  // w in (0, 2 pi] rounds onto [-pi, pi + 1 LSB]: both ends are the angle pi.
  if (r > kPiRaw || r <= -kPiRaw) {
    r = kPiRaw;
  }
  return Q<kFrac>::from_raw(static_cast<std::int32_t>(r));
}

}  // namespace auv::core::fixed
