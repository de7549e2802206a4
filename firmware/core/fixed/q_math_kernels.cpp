// Integer kernels of the fixed-point maths: exp2, sin/cos, atan, sqrt.
#include "firmware/core/fixed/q_math_kernels.hpp"

#include <initializer_list>

#include "firmware/core/fixed/q_format.hpp"

namespace auv::core::fixed::detail {

namespace {

/// a * b / 2^30, rounded (a, b in Q.30, |a b| < 2^62).
std::int64_t mul_q30(std::int64_t a, std::int64_t b) {
  return round_shift(a * b, 30);
}

/// value / divisor rounded to nearest, ties away from zero (|value| < 2^31, divisor > 0):
/// a 32-bit division (the hardware's), not a 64-bit one (a library call on ARM).
std::int64_t div_small(std::int64_t value, std::int32_t divisor) {
  const auto v = static_cast<std::int32_t>(value);
  const std::int32_t half = divisor / 2;
  return v >= 0 ? (v + half) / divisor : -((-v + half) / divisor);
}

// 2^(j/8) in Q.31, j = 0..7: round(2^(j/8) 2^31).
constexpr std::uint32_t kExp2EighthsQ31[8] = {2147483648u, 2341847524u, 2553802834u, 2784941738u,
                                              3037000500u, 3311872529u, 3611622603u, 3938502376u};
// (ln 2)^k / k! in Q.32, k = 0..5: the series of 2^s = e^(s ln 2).
constexpr std::uint64_t kExp2SeriesQ32[6] = {4294967296u, 2977044472u, 1031764991u,
                                             238388332u,  41309550u,   5726720u};

// 1 / (2k + 1) in Q.30, k = 0..6: the odd series of atan.
constexpr std::int64_t kAtanSeriesQ30[7] = {1073741824, 357913941, 214748365, 153391689,
                                            119304647,  97612893,  82595525};
constexpr std::int64_t kTanPiOver12Q30 = 287708255;  // round(tan(pi/12) 2^30)
constexpr std::int64_t kSqrt3Q30 = 1859775393;       // round(sqrt(3) 2^30)
constexpr std::int64_t kPiOver6Q30 = 562209904;      // round(pi/6 2^30)

}  // namespace

std::uint32_t exp2_fraction_q30(std::uint32_t f_q32) {
  // 2^f = 2^(j/8) 2^s, j the top three bits of f, s the rest (< 1/8): 2^s = e^(s ln 2) by
  // its Taylor series to (s ln 2)^5 / 5!, leaving (s ln 2)^6 / 720 < 6e-10 (below 2^-30),
  // evaluated by Horner in s with the coefficients (ln 2)^k / k! in Q.32: no division.
  const std::uint32_t j = f_q32 >> 29;
  const std::uint64_t s_q32 = f_q32 & 0x1FFFFFFFu;
  constexpr std::uint64_t kHalf = std::uint64_t{1} << 31;
  std::uint64_t p = kExp2SeriesQ32[5];
  for (int k = 4; k >= 1; --k) {
    p = kExp2SeriesQ32[k] + ((s_q32 * p + kHalf) >> 32);  // s p < 2^61
  }
  const std::uint64_t two_s_q30 = ((std::uint64_t{1} << 32) + ((s_q32 * p + kHalf) >> 32) + 2) >> 2;
  // Table (Q.31, < 2^32) times 2^s (Q.30, < 2^30.13): < 2^63, then Q.61 -> Q.30.
  const std::uint64_t product = std::uint64_t{kExp2EighthsQ31[j]} * two_s_q30;
  return static_cast<std::uint32_t>((product + (std::uint64_t{1} << 30)) >> 31);
}

SinCos sincos_q30(std::int32_t r_q30) {
  const std::int64_t r = r_q30;
  const std::int64_t r2 = mul_q30(r, r);
  // sin r = r (1 - r^2/(2 3) (1 - r^2/(4 5) (1 - r^2/(6 7) (1 - r^2/(8 9))))): to r^9 / 9!,
  // leaving r^11 / 11! < 2e-9 at pi/4. cos to r^10 / 10!, leaving < 2e-10.
  std::int64_t s = kOneQ30;
  for (const std::int32_t d : {72, 42, 20, 6}) {
    s = kOneQ30 - div_small(mul_q30(r2, s), d);
  }
  std::int64_t c = kOneQ30;
  for (const std::int32_t d : {90, 56, 30, 12, 2}) {
    c = kOneQ30 - div_small(mul_q30(r2, c), d);
  }
  return {static_cast<std::int32_t>(mul_q30(r, s)), static_cast<std::int32_t>(c)};
}

std::int32_t atan_unit_q30(std::int64_t t_q30) {
  // Above tan(pi/12): atan(t) = pi/6 + atan((sqrt(3) t - 1) / (t + sqrt(3))), whose argument
  // is within +-tan(pi/12) = 0.268; there the odd series to u^13 / 13 leaves < 2e-10.
  std::int64_t u = t_q30;
  std::int64_t base = 0;
  if (t_q30 > kTanPiOver12Q30) {
    const std::int64_t numerator = mul_q30(t_q30, kSqrt3Q30) - kOneQ30;
    u = divide_rounded(numerator * kOneQ30, t_q30 + kSqrt3Q30);
    base = kPiOver6Q30;
  }
  const std::int64_t u2 = mul_q30(u, u);
  std::int64_t p = kAtanSeriesQ30[6];
  for (int k = 5; k >= 0; --k) {
    p = kAtanSeriesQ30[k] - mul_q30(u2, p);
  }
  return static_cast<std::int32_t>(base + mul_q30(u, p));
}

std::uint64_t isqrt_rounded(std::uint64_t n) {
  // Digit by digit, two bits per step: bounded time (32 steps), no division.
  std::uint64_t remainder = n;
  std::uint64_t root = 0;
  std::uint64_t bit = std::uint64_t{1} << 62;
  while (bit > remainder) {
    bit >>= 2;
  }
  while (bit != 0) {
    if (remainder >= root + bit) {
      remainder -= root + bit;
      root = (root >> 1) + bit;
    } else {
      root >>= 1;
    }
    bit >>= 2;
  }
  // root = floor(sqrt(n)), remainder = n - root^2; round up when n > (root + 1/2)^2.
  return remainder > root ? root + 1 : root;
}

}  // namespace auv::core::fixed::detail
