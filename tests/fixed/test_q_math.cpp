// The fixed-point maths against the float reference (the float facade: std:: on float) and
// against the exact value (double) of the same quantised input, over each function's input
// range, exhaustively where the range has few enough Q15.16 values. Each test prints the
// worst error it found (LSB = 2^-16) and holds a bound; docs/fixed-point.md lists them.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>

#include "firmware/core/fixed/formats.hpp"
#include "firmware/core/fixed/q_math.hpp"

// CppUTest last: its leak-detection macros redefine new.
#include <CppUTest/TestHarness.h>

namespace {

namespace fx = auv::core::fixed;
using fx::kMaxRaw;
using fx::LargeQ;
using fx::RealQ;

constexpr double kLsb = 1.0 / 65536.0;

double value(RealQ q) {
  return q.raw() * kLsb;
}

/// Worst errors of one function in LSB: against the exact value and against float.
struct Worst {
  double exact = 0.0;
  double exact_at = 0.0;
  double vs_float = 0.0;
  double vs_float_at = 0.0;

  void add(double input, double fixed, double exact_value, double float_value) {
    const double e = std::fabs(fixed - exact_value) / kLsb;
    const double f = std::fabs(fixed - float_value) / kLsb;
    if (e > exact) {
      exact = e;
      exact_at = input;
    }
    if (f > vs_float) {
      vs_float = f;
      vs_float_at = input;
    }
  }
  void print(const char* name, const char* range) const {
    std::printf(
        "\n  %-7s over %-28s worst |error| %.3f LSB vs exact (at %.6g), %.3f LSB vs float (at "
        "%.6g)",
        name, range, exact, exact_at, vs_float, vs_float_at);
  }
};

RealQ raw(std::int64_t r) {
  return RealQ::from_raw(static_cast<std::int32_t>(r));
}

}  // namespace

TEST_GROUP(QMath){};

TEST(QMath, ExpIsWithinHalfAnLsbPlusTwoToTheMinus28RelativeExhaustively) {
  Worst w;
  double worst_excess = 0.0;  // beyond 1/2 LSB + 2^-28 |e^x| (the Q.30 mantissa's precision)
  // Below -11.1 the value is under half an LSB; above ln(32768) = 10.397 it saturates.
  for (std::int64_t r = -12 * 65536; r <= static_cast<std::int64_t>(10.397 * 65536); ++r) {
    const double x = r * kLsb;
    const double got = value(fx::exp(raw(r)));
    const double exact = std::exp(x);
    w.add(x, got, exact, std::exp(static_cast<float>(x)));
    worst_excess = std::fmax(worst_excess,
                             std::fabs(got - exact) / kLsb - 0.5 - std::ldexp(exact, -28) / kLsb);
  }
  w.print("exp", "[-12, 10.397] (all values)");
  // Float's own error there is 2^-24 relative, 16 times more (the "vs float" column).
  CHECK(worst_excess <= 1e-3);
}

TEST(QMath, ExpOverTheRbfRangeMatchesFloatToHalfAnLsb) {
  Worst w;  // -distance^2 <= 0: the network basis, where float is far finer than an LSB
  for (std::int64_t r = -20 * 65536; r <= 0; ++r) {
    const double x = r * kLsb;
    w.add(x, value(fx::exp(raw(r))), std::exp(x), std::exp(static_cast<float>(x)));
  }
  w.print("exp", "[-20, 0] (RBF basis)");
  CHECK(w.vs_float <= 0.5 + 1e-3);
}

TEST(QMath, ExpSaturatesAboveAndUnderflowsToZeroBelow) {
  CHECK_EQUAL(kMaxRaw, fx::exp(RealQ::from_double(10.4)).raw());
  CHECK_EQUAL(kMaxRaw, fx::exp(RealQ::max()).raw());
  CHECK_EQUAL(0, fx::exp(RealQ::from_double(-12.0)).raw());
  CHECK_EQUAL(0, fx::exp(RealQ::min()).raw());
  CHECK_EQUAL(65536, fx::exp(RealQ::from_raw(0)).raw());
}

TEST(QMath, SinAndCosAreWithinHalfAnLsbExhaustivelyOverTwoTurns) {
  Worst ws;
  Worst wc;
  for (std::int64_t r = -411775; r <= 411775; ++r) {  // [-2 pi, 2 pi]
    const double x = r * kLsb;
    const fx::SinCosQ<16> sc = fx::sincos(raw(r));
    ws.add(x, value(sc.sin), std::sin(x), std::sin(static_cast<float>(x)));
    wc.add(x, value(sc.cos), std::cos(x), std::cos(static_cast<float>(x)));
  }
  ws.print("sin", "[-2 pi, 2 pi] (all values)");
  wc.print("cos", "[-2 pi, 2 pi] (all values)");
  CHECK(ws.exact <= 0.5 + 1e-3);
  CHECK(wc.exact <= 0.5 + 1e-3);
  CHECK(ws.vs_float <= 0.5 + 1e-2);
  CHECK(wc.vs_float <= 0.5 + 1e-2);
}

TEST(QMath, SinAndCosStayAccurateForLargeAngles) {
  Worst ws;
  Worst wc;
  std::mt19937_64 rng(1);
  for (int i = 0; i < 1000000; ++i) {
    const auto r = static_cast<std::int32_t>(rng());
    const double x = RealQ::from_raw(r).raw() * kLsb;
    const fx::SinCosQ<16> sc = fx::sincos(RealQ::from_raw(r));
    ws.add(x, value(sc.sin), std::sin(x), std::sin(static_cast<float>(x)));
    wc.add(x, value(sc.cos), std::cos(x), std::cos(static_cast<float>(x)));
  }
  ws.print("sin", "[-32768, 32768] (1e6 random)");
  wc.print("cos", "[-32768, 32768] (1e6 random)");
  // The reduction uses 2/pi to 2^-33: up to 32768 rad that adds < 0.4 LSB.
  CHECK(ws.exact <= 1.0);
  CHECK(wc.exact <= 1.0);
}

TEST(QMath, SinIsOddAndCosEvenExactly) {
  for (std::int32_t r = 0; r < 500000; r += 7) {
    CHECK_EQUAL(-fx::sin(RealQ::from_raw(r)).raw(), fx::sin(RealQ::from_raw(-r)).raw());
    CHECK_EQUAL(fx::cos(RealQ::from_raw(r)).raw(), fx::cos(RealQ::from_raw(-r)).raw());
  }
}

TEST(QMath, AtanIsWithinHalfAnLsbExhaustively) {
  Worst w;
  for (std::int64_t r = -64 * 65536; r <= 64 * 65536; ++r) {
    const double x = r * kLsb;
    w.add(x, value(fx::atan(raw(r))), std::atan(x), std::atan(static_cast<float>(x)));
  }
  std::mt19937_64 rng(2);
  for (int i = 0; i < 1000000; ++i) {
    const RealQ q = RealQ::from_raw(static_cast<std::int32_t>(rng()));
    const double x = value(q);
    w.add(x, value(fx::atan(q)), std::atan(x), std::atan(static_cast<float>(x)));
  }
  w.print("atan", "[-64, 64] all, +-32768 random");
  CHECK(w.exact <= 0.5 + 1e-3);
  CHECK(w.vs_float <= 0.5 + 1e-2);
}

TEST(QMath, Atan2IsWithinHalfAnLsbOverAllQuadrants) {
  Worst w;
  std::mt19937_64 rng(3);
  auto check = [&w](RealQ y, RealQ x) {
    const double dy = value(y);
    const double dx = value(x);
    w.add(dy, value(fx::atan2(y, x)), std::atan2(dy, dx),
          std::atan2(static_cast<float>(dy), static_cast<float>(dx)));
  };
  for (int i = 0; i < 2000000; ++i) {
    // Magnitudes from 1 LSB to the limit, both signs: every octant and ratio.
    const int by = static_cast<int>(rng() % 32);
    const int bx = static_cast<int>(rng() % 32);
    const auto y = static_cast<std::int64_t>(rng() & ((std::uint64_t{1} << by) - 1u));
    const auto x = static_cast<std::int64_t>(rng() & ((std::uint64_t{1} << bx) - 1u));
    check(raw((rng() & 1u) ? -y : y), raw((rng() & 1u) ? -x : x));
  }
  w.print("atan2", "all quadrants (2e6 random)");
  CHECK(w.exact <= 0.5 + 1e-3);
  CHECK(w.vs_float <= 0.5 + 1e-2);
}

TEST(QMath, Atan2OnTheAxes) {
  const RealQ one = RealQ::from_double(1.0);
  const RealQ zero = RealQ::from_raw(0);
  const std::int32_t pi = 205887;
  CHECK_EQUAL(0, fx::atan2(zero, zero).raw());
  CHECK_EQUAL(0, fx::atan2(zero, one).raw());
  CHECK_EQUAL(pi, fx::atan2(zero, -one).raw());  // +pi (no -0 in fixed point)
  CHECK_EQUAL((pi + 1) / 2, fx::atan2(one, zero).raw());
  CHECK_EQUAL(-(pi + 1) / 2, fx::atan2(-one, zero).raw());
  CHECK_EQUAL(fx::atan2(RealQ::max(), RealQ::max()).raw(), fx::atan2(one, one).raw());
}

TEST(QMath, SqrtIsRoundedToNearestOverTheWholeRange) {
  Worst w;
  for (std::int64_t r = 0; r <= 4 * 65536; ++r) {
    const double x = r * kLsb;
    w.add(x, value(fx::sqrt(raw(r))), std::sqrt(x), std::sqrt(static_cast<float>(x)));
  }
  std::mt19937_64 rng(4);
  for (int i = 0; i < 2000000; ++i) {
    const RealQ q = RealQ::from_raw(static_cast<std::int32_t>(rng() & 0x7FFFFFFFu));
    const double x = value(q);
    w.add(x, value(fx::sqrt(q)), std::sqrt(x), std::sqrt(static_cast<float>(x)));
  }
  w.print("sqrt", "[0, 4] all, [0, 32768] random");
  CHECK(w.exact <= 0.5 + 1e-6);
  CHECK_EQUAL(0, fx::sqrt(RealQ::from_double(-4.0)).raw());
}

TEST(QMath, SqrtOfALargeQuantityIsRoundedToNearest) {
  Worst w;  // rpm^2 (Q23.8, up to 8.4e6) -> rpm (Q15.16): the propeller map
  std::mt19937_64 rng(5);
  for (int i = 0; i < 2000000; ++i) {
    const LargeQ q = LargeQ::from_raw(static_cast<std::int32_t>(rng() & 0x7FFFFFFFu));
    const double x = q.raw() / 256.0;
    w.add(x, value(fx::sqrt_to<16>(q)), std::sqrt(x), std::sqrt(static_cast<float>(x)));
  }
  w.print("sqrt", "Q23.8 [0, 8.4e6] -> Q15.16");
  CHECK(w.exact <= 0.5 + 1e-6);
}

TEST(QMath, HypotHasNoIntermediateOverflow) {
  Worst w;
  std::mt19937_64 rng(8);
  for (int i = 0; i < 2000000; ++i) {
    const RealQ a = RealQ::from_raw(static_cast<std::int32_t>(rng()) / 2);
    const RealQ b = RealQ::from_raw(static_cast<std::int32_t>(rng()) / 2);
    const double da = value(a);
    const double db = value(b);
    const double exact = std::sqrt(da * da + db * db);
    if (exact < 32767.0) {
      const float fa = static_cast<float>(da);
      const float fb = static_cast<float>(db);
      w.add(da, value(fx::hypot(a, b)), exact, std::sqrt(fa * fa + fb * fb));
    }
  }
  w.print("hypot", "|a|, |b| < 16384 (2e6 random)");
  CHECK(w.exact <= 0.5 + 1e-6);
  // 150 m legs: 150^2 overflows Q15.16, the hypot does not.
  DOUBLES_EQUAL(250.0, value(fx::hypot(RealQ::from_double(150.0), RealQ::from_double(200.0))),
                kLsb);
  CHECK_EQUAL(kMaxRaw, fx::hypot(RealQ::from_double(30000.0), RealQ::from_double(30000.0)).raw());
}

TEST(QMath, WrapPiMatchesTheExactRemainderOverTheWholeRange) {
  Worst w;
  double inner_worst = 0.0;
  std::mt19937_64 rng(9);
  const double pi_q = 205887 * kLsb;
  auto exact_wrap = [](double x) {
    double v = std::fmod(x + M_PI, 2.0 * M_PI);
    if (v <= 0.0) {
      v += 2.0 * M_PI;
    }
    return v - M_PI;
  };
  for (int i = 0; i < 2000000; ++i) {
    const RealQ q = RealQ::from_raw(static_cast<std::int32_t>(rng()));
    const double x = value(q);
    const double got = value(fx::wrap_pi(q));
    CHECK(got > -pi_q && got <= pi_q);
    // On the circle: near +-pi the two ends are one angle. kPi = round(pi 2^16) is 0.42 LSB
    // below pi, so an angle in (-pi, -kPi] has no value of its own in (-kPi, kPi]: within
    // 2 LSB of +-pi the error may reach 0.5 + 2 x 0.42 LSB.
    double exact = exact_wrap(x);
    exact += 2.0 * M_PI * std::round((got - exact) / (2.0 * M_PI));
    if (std::fabs(exact) < M_PI - 2.0 * kLsb) {
      inner_worst = std::fmax(inner_worst, std::fabs(got - exact) / kLsb);
    }
    w.add(x, got, exact, exact);  // no float column: float's fmod of a large angle is far off
  }
  w.print("wrap_pi", "[-32768, 32768] (2e6 random)");
  std::printf(", %.3f LSB away from +-pi", inner_worst);
  CHECK(inner_worst <= 0.5 + 1e-3);
  CHECK(w.exact <= 0.5 + 2.0 * 0.4161 + 1e-3);
  CHECK_EQUAL(205887, fx::wrap_pi(RealQ::from_raw(205887)).raw());   // pi stays pi
  CHECK_EQUAL(205887, fx::wrap_pi(RealQ::from_raw(-205887)).raw());  // -pi becomes pi
  CHECK_EQUAL(0, fx::wrap_pi(RealQ::from_raw(0)).raw());
}
