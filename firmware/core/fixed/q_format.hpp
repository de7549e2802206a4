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

/// numerator / denominator rounded to nearest (ties away from zero), saturated; a zero
/// denominator gives the saturated value of the numerator's sign.
[[nodiscard]] constexpr std::int32_t divide_rounded(std::int64_t numerator,
                                                    std::int64_t denominator) {
  if (denominator == 0) {
    return numerator > 0 ? kMaxRaw : (numerator < 0 ? kMinRaw : 0);
  }
  const bool negative = (numerator < 0) != (denominator < 0);
  const std::uint64_t n = numerator < 0 ? 0u - static_cast<std::uint64_t>(numerator)
                                        : static_cast<std::uint64_t>(numerator);
  const std::uint64_t d = denominator < 0 ? 0u - static_cast<std::uint64_t>(denominator)
                                          : static_cast<std::uint64_t>(denominator);
  std::uint64_t q = n / d;
  if (n % d >= d - n % d) {  // remainder >= d / 2, without overflow
    ++q;
  }
  if (q > static_cast<std::uint64_t>(kMaxRaw)) {
    return negative ? kMinRaw : kMaxRaw;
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
