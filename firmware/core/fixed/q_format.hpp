// Q-format fixed-point numbers: 32-bit signed storage, kFrac fraction bits, value =
// raw / 2^kFrac. The scalar types of the fixed-point core build (real.hpp, docs/fixed-point.md).
//
// Arithmetic rules, the same for every operation:
//   - intermediates are 64-bit (a product of two raws is exact, a quotient's numerator is
//     shifted in 64 bits), so nothing is lost before the one final rounding;
//   - rounding is to nearest, ties away from zero (symmetric: f(-x) = -f(x) exactly, and no
//     drift of an integrator fed alternating signs);
//   - results saturate to [-(2^31 - 1), 2^31 - 1] raw, never wrap. The range is symmetric
//     so that negation and abs can never overflow;
//   - a division by zero gives the saturated value of the numerator's sign (0 / 0 = 0).
// Mixed formats never meet in an operator: `mul<To>(a, b)` and `div<To>(a, b)` name the
// format of the result, and conversions between formats are explicit. Nothing here uses
// floating point at run time; from_double is for constants folded at compile time.
#pragma once

#include <concepts>
#include <cstdint>
#include <type_traits>

namespace auv::core::fixed {

inline constexpr std::int32_t kMaxRaw = 2147483647;  ///< 2^31 - 1
inline constexpr std::int32_t kMinRaw = -kMaxRaw;    ///< symmetric: -INT32_MIN never occurs

/// raw clamped to [kMinRaw, kMaxRaw].
[[nodiscard]] constexpr std::int32_t saturate(std::int64_t raw) {
  return raw > kMaxRaw ? kMaxRaw : (raw < kMinRaw ? kMinRaw : static_cast<std::int32_t>(raw));
}

/// value / 2^shift rounded to nearest, ties away from zero (shift >= 0).
[[nodiscard]] constexpr std::int64_t round_shift(std::int64_t value, int shift) {
  if (shift <= 0) {
    return value;
  }
  if (shift > 62) {
    return 0;  // |value| < 2^62 everywhere here: less than half of 2^shift
  }
  const std::int64_t half = std::int64_t{1} << (shift - 1);
  // Shifting the magnitude keeps the rounding symmetric about zero.
  return value >= 0 ? (value + half) >> shift : -((-value + half) >> shift);
}

/// value / 2^shift rounded to nearest (ties up), unsigned, 0 < shift < 64.
[[nodiscard]] constexpr std::uint64_t round_shift_unsigned(std::uint64_t value, int shift) {
  return (value >> shift) + ((value >> (shift - 1)) & 1u);
}

/// value * 2^shift saturated to the 32-bit range (shift >= 0).
[[nodiscard]] constexpr std::int32_t saturating_shift_left(std::int64_t value, int shift) {
  if (shift > 31) {
    return value > 0 ? kMaxRaw : (value < 0 ? kMinRaw : 0);
  }
  const std::int64_t limit = std::int64_t{kMaxRaw} >> shift;
  if (value > limit) {
    return kMaxRaw;
  }
  if (value < -limit) {
    return kMinRaw;
  }
  return saturate(value * (std::int64_t{1} << shift));
}

/// An integer of any type as int64, clamped to the 32-bit range (it saturates anyway).
template <std::integral I>
[[nodiscard]] constexpr std::int64_t clamp_integer(I value) {
  if constexpr (std::is_unsigned_v<I>) {
    return value > static_cast<std::uint64_t>(kMaxRaw) ? std::int64_t{kMaxRaw}
                                                       : static_cast<std::int64_t>(value);
  } else {
    const auto v = static_cast<std::int64_t>(value);
    return v > kMaxRaw ? std::int64_t{kMaxRaw} : (v < kMinRaw ? std::int64_t{kMinRaw} : v);
  }
}

/// value * 2^shift (shift of either sign), rounded and saturated to 32 bits.
[[nodiscard]] constexpr std::int32_t rescale(std::int64_t value, int shift) {
  return shift >= 0 ? saturating_shift_left(value, shift) : saturate(round_shift(value, -shift));
}

/// Quotient and remainder of a 64-bit by a 32-bit unsigned division whose quotient fits
/// 32 bits (n / 2^32 < d): two 32-bit hardware divisions on 16-bit digits, normalised so
/// that each estimate is at most 2 too large (Knuth's algorithm D, base 2^16). Written out
/// so that no 64-bit division helper of the C library is linked (__aeabi_uldivmod on ARM).
struct Division32 {
  std::uint32_t quotient;
  std::uint32_t remainder;
};
[[nodiscard]] constexpr Division32 divide_64_by_32(std::uint64_t n, std::uint32_t d) {
  const int s = __builtin_clz(d);  // d != 0; normalise so the top bit of d is set
  const std::uint32_t v = d << s;
  const std::uint64_t u = n << s;  // no bit is lost: n < d 2^32
  const auto u_high = static_cast<std::uint32_t>(s == 0 ? n >> 32 : (n >> (32 - s)));
  const auto u_low = static_cast<std::uint32_t>(u);
  const std::uint32_t v1 = v >> 16;
  const std::uint32_t v0 = v & 0xFFFFu;
  // One 16-bit digit of the quotient from a 48-bit partial remainder (high 32 bits + digit).
  auto digit = [v, v1, v0](std::uint32_t high, std::uint32_t next16) {
    std::uint64_t q = high / v1;
    std::uint64_t r = high - q * v1;
    while (q > 0xFFFFu || q * v0 > ((r << 16) | next16)) {
      --q;
      r += v1;
      if (r > 0xFFFFu) {
        break;
      }
    }
    const std::uint64_t partial = ((std::uint64_t{high} << 16) | next16) - q * v;
    return Division32{static_cast<std::uint32_t>(q), static_cast<std::uint32_t>(partial)};
  };
  const Division32 q1 = digit(u_high, u_low >> 16);
  const Division32 q0 = digit(q1.remainder, u_low & 0xFFFFu);
  return {(q1.quotient << 16) | q0.quotient, q0.remainder >> s};
}

/// numerator / denominator rounded to nearest (ties away from zero), saturated; a zero
/// denominator gives the saturated value of the numerator's sign. |denominator| < 2^32.
// Out of line: the division sites of the laws share one copy (flash on the target).
[[nodiscard, gnu::noinline]] constexpr std::int32_t divide_rounded(std::int64_t numerator,
                                                                   std::int64_t denominator) {
  if (denominator == 0) {
    return numerator > 0 ? kMaxRaw : (numerator < 0 ? kMinRaw : 0);
  }
  const bool negative = (numerator < 0) != (denominator < 0);
  const std::int32_t saturated = negative ? kMinRaw : kMaxRaw;
  const std::uint64_t n = numerator < 0 ? 0u - static_cast<std::uint64_t>(numerator)
                                        : static_cast<std::uint64_t>(numerator);
  const auto d = static_cast<std::uint32_t>(denominator < 0 ? -denominator : denominator);
  if ((n >> 32) >= d) {
    return saturated;  // the quotient needs more than 32 bits
  }
#if __SIZEOF_POINTER__ >= 8
  // A 64-bit target divides 64 bits in one instruction; the same exact quotient.
  const Division32 qr{static_cast<std::uint32_t>(n / d), static_cast<std::uint32_t>(n % d)};
#else
  const Division32 qr = divide_64_by_32(n, d);
#endif
  std::uint64_t q = qr.quotient;
  if (qr.remainder >= d - qr.remainder) {  // remainder >= d / 2, without overflow
    ++q;
  }
  if (q > static_cast<std::uint64_t>(kMaxRaw)) {
    return saturated;
  }
  const auto magnitude = static_cast<std::int32_t>(q);
  return negative ? -magnitude : magnitude;
}

template <int kFrac>
class Q {
 public:
  static_assert(kFrac >= 0 && kFrac <= 32, "0..32 fraction bits in 32-bit storage");
  static constexpr int kFractionBits = kFrac;

  Q() = default;  // trivial, like float: value-initialise (Q{}) for zero

  /// An integer value, saturated.
  template <std::integral I>
  constexpr explicit Q(I value) : raw_(rescale(clamp_integer(value), kFrac)) {}

  /// The same value in another format: rounded to nearest, saturated.
  template <int kOther>
  constexpr explicit Q(Q<kOther> other) : raw_(rescale(other.raw(), kFrac - kOther)) {}

  [[nodiscard]] static constexpr Q from_raw(std::int32_t raw) {
    Q q;
    q.raw_ = raw < kMinRaw ? kMinRaw : raw;
    return q;
  }

  /// Compile-time constants (the literal helpers of real.hpp): rounded to nearest,
  /// saturated, NaN -> 0.
  [[nodiscard]] static constexpr Q from_double(double value) {
    const double scaled = value * static_cast<double>(std::int64_t{1} << kFrac);
    if (!(scaled == scaled)) {
      return from_raw(0);
    }
    if (scaled >= static_cast<double>(kMaxRaw)) {
      return from_raw(kMaxRaw);
    }
    if (scaled <= static_cast<double>(kMinRaw)) {
      return from_raw(kMinRaw);
    }
    const double rounded = scaled >= 0.0 ? scaled + 0.5 : scaled - 0.5;
    return from_raw(static_cast<std::int32_t>(rounded));  // truncation after the half
  }

  [[nodiscard]] static constexpr Q max() { return from_raw(kMaxRaw); }
  [[nodiscard]] static constexpr Q min() { return from_raw(kMinRaw); }
  /// The smallest positive value, 2^-kFrac.
  [[nodiscard]] static constexpr Q epsilon() { return from_raw(1); }

  [[nodiscard]] constexpr std::int32_t raw() const { return raw_; }

  friend constexpr Q operator+(Q a, Q b) {
    return from_raw(saturate(std::int64_t{a.raw_} + std::int64_t{b.raw_}));
  }
  friend constexpr Q operator-(Q a, Q b) {
    return from_raw(saturate(std::int64_t{a.raw_} - std::int64_t{b.raw_}));
  }
  friend constexpr Q operator-(Q a) { return from_raw(-a.raw_); }
  friend constexpr Q operator*(Q a, Q b) {
    return from_raw(saturate(round_shift(std::int64_t{a.raw_} * std::int64_t{b.raw_}, kFrac)));
  }
  friend constexpr Q operator/(Q a, Q b) {
    return from_raw(divide_rounded(std::int64_t{a.raw_} * (std::int64_t{1} << kFrac), b.raw_));
  }

  constexpr Q& operator+=(Q b) { return *this = *this + b; }
  constexpr Q& operator-=(Q b) { return *this = *this - b; }
  constexpr Q& operator*=(Q b) { return *this = *this * b; }
  constexpr Q& operator/=(Q b) { return *this = *this / b; }

  friend constexpr bool operator==(Q a, Q b) { return a.raw_ == b.raw_; }
  friend constexpr bool operator!=(Q a, Q b) { return a.raw_ != b.raw_; }
  friend constexpr bool operator<(Q a, Q b) { return a.raw_ < b.raw_; }
  friend constexpr bool operator<=(Q a, Q b) { return a.raw_ <= b.raw_; }
  friend constexpr bool operator>(Q a, Q b) { return a.raw_ > b.raw_; }
  friend constexpr bool operator>=(Q a, Q b) { return a.raw_ >= b.raw_; }

 private:
  std::int32_t raw_;
};

/// a * b in the format To: one exact 64-bit product, one rounding, saturated.
template <class To, int kA, int kB>
[[nodiscard]] constexpr To mul(Q<kA> a, Q<kB> b) {
  const std::int64_t product = std::int64_t{a.raw()} * std::int64_t{b.raw()};
  return To::from_raw(rescale(product, To::kFractionBits - kA - kB));
}

/// a / b in the format To: the numerator shifted in 64 bits, one rounding, saturated;
/// b = 0 gives the saturated value of a's sign.
template <class To, int kA, int kB>
[[nodiscard]] constexpr To div(Q<kA> a, Q<kB> b) {
  constexpr int kShift = To::kFractionBits + kB - kA;  // result raw = a.raw 2^kShift / b.raw
  static_assert(kShift >= -31 && kShift <= 32, "the numerator must stay inside 64 bits");
  if constexpr (kShift >= 0) {
    return To::from_raw(
        divide_rounded(std::int64_t{a.raw()} * (std::int64_t{1} << kShift), b.raw()));
  } else {
    return To::from_raw(
        divide_rounded(a.raw(), std::int64_t{b.raw()} * (std::int64_t{1} << -kShift)));
  }
}

}  // namespace auv::core::fixed
