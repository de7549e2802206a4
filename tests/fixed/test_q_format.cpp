// Q-format arithmetic: exact rounding to nearest (ties away from zero) against a 128-bit
// reference, saturation at the range limits (never a wrap), division by zero, conversions
// between the three formats of the core.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>

#include "firmware/core/fixed/formats.hpp"
#include "firmware/core/fixed/q_convert.hpp"
#include "firmware/core/fixed/q_format.hpp"

// CppUTest last: its leak-detection macros redefine new.
#include <CppUTest/TestHarness.h>

namespace {

using auv::core::fixed::div;
using auv::core::fixed::kMaxRaw;
using auv::core::fixed::kMinRaw;
using auv::core::fixed::LargeQ;
using auv::core::fixed::mul;
using auv::core::fixed::Q;
using auv::core::fixed::RealQ;
using auv::core::fixed::SmallQ;

using Wide = __int128;

/// value / 2^shift, rounded to nearest with ties away from zero, saturated: the reference.
std::int32_t reference_shift(Wide value, int shift) {
  Wide r = value;
  if (shift > 0) {
    const Wide half = Wide{1} << (shift - 1);
    r = value >= 0 ? (value + half) >> shift : -((-value + half) >> shift);
  } else if (shift < 0) {
    r = value * (Wide{1} << -shift);
  }
  if (r > kMaxRaw) {
    return kMaxRaw;
  }
  if (r < kMinRaw) {
    return kMinRaw;
  }
  return static_cast<std::int32_t>(r);
}

/// n / d rounded to nearest with ties away from zero, saturated (d != 0).
std::int32_t reference_divide(Wide n, Wide d) {
  const bool negative = (n < 0) != (d < 0);
  const Wide an = n < 0 ? -n : n;
  const Wide ad = d < 0 ? -d : d;
  Wide q = an / ad;
  if (2 * (an % ad) >= ad) {
    ++q;
  }
  if (q > kMaxRaw) {
    return negative ? kMinRaw : kMaxRaw;
  }
  return static_cast<std::int32_t>(negative ? -q : q);
}

std::int32_t random_raw(std::mt19937_64& rng) {
  // Magnitudes spread over every bit length, both signs, and the extremes.
  const int bits = static_cast<int>(rng() % 32);
  const auto magnitude = static_cast<std::int64_t>(rng() & ((std::uint64_t{1} << bits) - 1u));
  const std::int64_t v = (rng() & 1u) ? -magnitude : magnitude;
  return static_cast<std::int32_t>(v < kMinRaw ? kMinRaw : v);
}

}  // namespace

TEST_GROUP(QFormat){};

TEST(QFormat, LiteralsRoundToNearestTiesAwayFromZero) {
  CHECK_EQUAL(65536, RealQ::from_double(1.0).raw());
  CHECK_EQUAL(1, RealQ::from_double(0.5 / 65536).raw());    // a tie: away from zero
  CHECK_EQUAL(-1, RealQ::from_double(-0.5 / 65536).raw());  // symmetric
  CHECK_EQUAL(0, RealQ::from_double(0.49 / 65536).raw());
  CHECK_EQUAL(205887, RealQ::from_double(M_PI).raw());        // round(pi 2^16)
  CHECK_EQUAL(85899, SmallQ::from_double(2.0e-5).raw());      // b, 17 significant bits
  CHECK_EQUAL(12805632, LargeQ::from_double(50022.0).raw());  // I_y, exact
}

TEST(QFormat, LiteralsSaturateOutsideTheRangeAndNanIsZero) {
  CHECK_EQUAL(kMaxRaw, RealQ::from_double(40000.0).raw());
  CHECK_EQUAL(kMinRaw, RealQ::from_double(-40000.0).raw());
  CHECK_EQUAL(kMaxRaw, SmallQ::from_double(0.7).raw());
  CHECK_EQUAL(kMinRaw, SmallQ::from_double(-1.0).raw());
  CHECK_EQUAL(0, RealQ::from_double(std::nan("")).raw());
}

TEST(QFormat, RangeIsSymmetricSoNegationAndAbsNeverOverflow) {
  CHECK_EQUAL(-kMaxRaw, kMinRaw);
  CHECK_EQUAL(kMaxRaw, (-RealQ::min()).raw());
  CHECK_EQUAL(kMinRaw, RealQ::from_raw(INT32_MIN).raw());  // the one raw outside is clamped
}

TEST(QFormat, AdditionSaturatesAtBothLimitsInsteadOfWrapping) {
  const RealQ big = RealQ::from_double(30000.0);
  CHECK_EQUAL(kMaxRaw, (big + big).raw());
  CHECK_EQUAL(kMinRaw, (-big - big).raw());
  CHECK_EQUAL(kMaxRaw, (RealQ::max() + RealQ::epsilon()).raw());
  CHECK_EQUAL(kMinRaw, (RealQ::min() - RealQ::epsilon()).raw());
  CHECK_EQUAL(kMaxRaw - 1, (RealQ::max() - RealQ::epsilon()).raw());
  RealQ acc = RealQ::from_double(32000.0);
  for (int i = 0; i < 100; ++i) {
    acc += RealQ::from_double(100.0);  // an integrator running away stays at the limit
  }
  CHECK_EQUAL(kMaxRaw, acc.raw());
}

TEST(QFormat, MultiplicationSaturatesWithTheSignOfTheProduct) {
  const RealQ a = RealQ::from_double(200.0);
  CHECK_EQUAL(kMaxRaw, (a * a).raw());
  CHECK_EQUAL(kMinRaw, (-a * a).raw());
  CHECK_EQUAL(kMaxRaw, (-a * -a).raw());
  CHECK_EQUAL(kMaxRaw, (RealQ::max() * RealQ::max()).raw());
  CHECK_EQUAL(kMinRaw, (RealQ::max() * RealQ::min()).raw());
}

TEST(QFormat, MultiplicationRoundsTiesAwayFromZero) {
  const RealQ half = RealQ::from_double(0.5);
  CHECK_EQUAL(2, (RealQ::from_raw(3) * half).raw());                    // 1.5 LSB -> 2
  CHECK_EQUAL(-2, (RealQ::from_raw(-3) * half).raw());                  // -1.5 LSB -> -2
  CHECK_EQUAL(1, (RealQ::from_raw(1) * half).raw());                    // 0.5 LSB -> 1
  CHECK_EQUAL(0, (RealQ::from_raw(1) * RealQ::from_raw(32767)).raw());  // < 0.5 LSB
}

TEST(QFormat, DivisionByZeroSaturatesWithTheNumeratorsSign) {
  const RealQ zero = RealQ::from_raw(0);
  CHECK_EQUAL(kMaxRaw, (RealQ::from_double(1.0) / zero).raw());
  CHECK_EQUAL(kMinRaw, (RealQ::from_double(-1e-4) / zero).raw());
  CHECK_EQUAL(0, (zero / zero).raw());
  CHECK_EQUAL(kMaxRaw, div<LargeQ>(RealQ::from_double(1.0), SmallQ::from_raw(0)).raw());
}

TEST(QFormat, DivisionSaturatesAndRounds) {
  CHECK_EQUAL(kMaxRaw, (RealQ::from_double(30000.0) / RealQ::from_double(0.001)).raw());
  CHECK_EQUAL(kMinRaw, (RealQ::from_double(-30000.0) / RealQ::from_double(0.001)).raw());
  CHECK_EQUAL(kMaxRaw, (RealQ::min() / RealQ::from_double(-0.5)).raw());
  // 1/3 = 21845.33 LSB -> 21845; 2/3 = 43690.67 -> 43691; -2/3 -> -43691.
  CHECK_EQUAL(21845, (RealQ::from_double(1.0) / RealQ::from_double(3.0)).raw());
  CHECK_EQUAL(43691, (RealQ::from_double(2.0) / RealQ::from_double(3.0)).raw());
  CHECK_EQUAL(-43691, (RealQ::from_double(-2.0) / RealQ::from_double(3.0)).raw());
  CHECK_EQUAL(1, (RealQ::from_raw(1) / RealQ::from_double(2.0)).raw());  // a tie: away
}

TEST(QFormat, SameFormatOperationsMatchThe128BitReference) {
  std::mt19937_64 rng(6);
  for (int i = 0; i < 200000; ++i) {
    const RealQ a = RealQ::from_raw(random_raw(rng));
    const RealQ b = RealQ::from_raw(random_raw(rng));
    const Wide wa = a.raw();
    const Wide wb = b.raw();
    CHECK_EQUAL(reference_shift(wa + wb, 0), (a + b).raw());
    CHECK_EQUAL(reference_shift(wa - wb, 0), (a - b).raw());
    CHECK_EQUAL(reference_shift(wa * wb, 16), (a * b).raw());
    if (b.raw() != 0) {
      CHECK_EQUAL(reference_divide(wa << 16, wb), (a / b).raw());
    }
  }
}

TEST(QFormat, MixedFormatProductsAndQuotientsMatchThe128BitReference) {
  std::mt19937_64 rng(7);
  for (int i = 0; i < 100000; ++i) {
    const RealQ r = RealQ::from_raw(random_raw(rng));
    const SmallQ s = SmallQ::from_raw(random_raw(rng));
    const LargeQ l = LargeQ::from_raw(random_raw(rng));
    const Wide wr = r.raw();
    const Wide ws = s.raw();
    const Wide wl = l.raw();
    // The combinations the core uses (docs/fixed-point.md).
    CHECK_EQUAL(reference_shift(wr * ws, 16), (mul<SmallQ>(r, s)).raw());  // u0 b
    CHECK_EQUAL(reference_shift(wr * ws, 32), (mul<RealQ>(r, s)).raw());   // q2 Cd0
    CHECK_EQUAL(reference_shift(ws * wl, 24), (mul<RealQ>(s, l)).raw());   // Cd0 q3
    CHECK_EQUAL(reference_shift(wr * wl, 16), (mul<LargeQ>(r, l)).raw());  // M_ds u0
    CHECK_EQUAL(reference_shift(ws * wl, 32), (mul<LargeQ>(s, l)).raw());  // 0.017 q5
    if (s.raw() != 0) {
      CHECK_EQUAL(reference_divide(wr << 24, ws), (div<LargeQ>(r, s)).raw());  // num / (u0 b)
    }
    if (l.raw() != 0) {
      CHECK_EQUAL(reference_divide(wl << 16, wl), (div<RealQ>(l, l)).raw());
      CHECK_EQUAL(reference_divide(wr << 24, wl), (div<SmallQ>(r, l)).raw());  // 1 / I_y
      CHECK_EQUAL(reference_divide(wr << 8, wl), (div<RealQ>(r, l)).raw());    // N u^2 / I_z
    }
    if (r.raw() != 0) {
      CHECK_EQUAL(reference_divide(wr << 32, wr), (div<SmallQ>(r, r)).raw());
      CHECK_EQUAL(reference_divide(ws << 16, wr), (div<SmallQ>(s, r)).raw());
      CHECK_EQUAL(reference_divide(wl << 24, wr), (div<RealQ>(l, r)).raw());  // W / g
    }
  }
}

TEST(QFormat, ConversionsBetweenFormatsRoundAndSaturate) {
  CHECK_EQUAL(kMaxRaw, SmallQ(RealQ::from_double(0.75)).raw());  // beyond +-0.5
  CHECK_EQUAL(kMinRaw, SmallQ(RealQ::from_double(-3.0)).raw());
  CHECK_EQUAL(kMaxRaw, RealQ(LargeQ::from_double(1e6)).raw());
  CHECK_EQUAL(1, RealQ(SmallQ::from_raw(32768)).raw());  // 0.5 LSB of Real: away from zero
  CHECK_EQUAL(-1, RealQ(SmallQ::from_raw(-32768)).raw());
  CHECK_EQUAL(0, RealQ(SmallQ::from_raw(32767)).raw());
  CHECK_EQUAL(256 * 123, LargeQ(RealQ::from_double(123.0)).raw());
  CHECK_EQUAL(kMaxRaw, SmallQ(RealQ::from_double(1000.0)).raw());
}

TEST(QFormat, IntegersSaturate) {
  CHECK_EQUAL(3 << 16, RealQ(3).raw());
  CHECK_EQUAL(kMaxRaw, RealQ(100000).raw());
  CHECK_EQUAL(kMinRaw, RealQ(-100000).raw());
  CHECK_EQUAL(kMaxRaw, RealQ(std::uint64_t{1} << 63).raw());
  CHECK_EQUAL(kMaxRaw, SmallQ(1).raw());  // 1 is beyond +-0.5
  CHECK_EQUAL(7 << 8, LargeQ(std::size_t{7}).raw());
}

TEST(QFormat, SixtyFourByThirtyTwoDivisionMatchesTheNativeOne) {
  using auv::core::fixed::divide_64_by_32;
  std::mt19937_64 rng(10);
  for (int i = 0; i < 1000000; ++i) {
    // Divisors of every bit length (small ones and those with the top bit set included).
    const int bits = 1 + static_cast<int>(rng() % 32);
    auto d = static_cast<std::uint32_t>(rng() & ((std::uint64_t{1} << bits) - 1u));
    if (d == 0) {
      d = 1;
    }
    // A numerator whose quotient fits 32 bits: n < d 2^32.
    const std::uint64_t n = rng() % ((static_cast<std::uint64_t>(d) << 32) | 0xFFFFFFFFu);
    if ((n >> 32) >= d) {
      continue;
    }
    const auto qr = divide_64_by_32(n, d);
    CHECK_EQUAL(n / d, qr.quotient);
    CHECK_EQUAL(n % d, qr.remainder);
  }
  const auto edge = divide_64_by_32(0xFFFFFFFEFFFFFFFFull, 0xFFFFFFFFu);
  CHECK_EQUAL(0xFFFFFFFFu, edge.quotient);
  CHECK_EQUAL(0xFFFFFFFEu, edge.remainder);
}

TEST(QFormat, FloatsConvertFromTheirBitsRoundedToNearestAndSaturated) {
  using auv::core::fixed::from_float;
  std::mt19937_64 rng(11);
  for (int i = 0; i < 1000000; ++i) {
    // Floats of every exponent the formats can see, both signs.
    const auto bits = static_cast<std::uint32_t>(rng());
    float f = 0.0f;
    std::memcpy(&f, &bits, sizeof f);
    if (!std::isfinite(f)) {
      continue;
    }
    CHECK_EQUAL(RealQ::from_double(f).raw(), from_float<RealQ>(f).raw());
    CHECK_EQUAL(SmallQ::from_double(f).raw(), from_float<SmallQ>(f).raw());
    CHECK_EQUAL(LargeQ::from_double(f).raw(), from_float<LargeQ>(f).raw());
  }
  CHECK_EQUAL(0, from_float<RealQ>(std::nanf("")).raw());  // the boundary marks it invalid
  CHECK_EQUAL(kMaxRaw, from_float<RealQ>(INFINITY).raw());
  CHECK_EQUAL(kMinRaw, from_float<RealQ>(-INFINITY).raw());
  CHECK_EQUAL(kMaxRaw, from_float<RealQ>(1e30f).raw());
  CHECK_EQUAL(0, from_float<RealQ>(1e-30f).raw());
  CHECK_EQUAL(1, from_float<RealQ>(0.5f / 65536.0f).raw());  // a tie: away from zero
  CHECK_EQUAL(-1, from_float<RealQ>(-0.5f / 65536.0f).raw());
}
