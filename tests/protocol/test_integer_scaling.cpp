// protocol/integer_scaling.hpp: float <-> raw steps in integers, against an exact reference
// (long double on the host: x * N of a 24-bit float and N < 2^24 is exact in its 64-bit
// mantissa, and so is raw / N up to its last bit), for every scaled signal of the table.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>

#include "firmware/protocol/integer_scaling.hpp"
#include "firmware/protocol/table.hpp"

// After the standard headers: CppUTest's leak checks redefine new.
#include <CppUTest/TestHarness.h>

using namespace auv::protocol;

namespace {

std::int64_t reference_steps(float x, std::int64_t n, std::int64_t offset_steps = 0) {
  // x * n has at most 48 significant bits and offset_steps fits beside them for the
  // ranges below (|x * n| < 2^60 with the offset 0, < 2^40 with one): exact in 64 bits.
  const long double product = static_cast<long double>(x) * static_cast<long double>(n) -
                              static_cast<long double>(offset_steps);
  const long double magnitude = std::fabs(product);
  const long double whole = std::floor(magnitude);
  const auto rounded = static_cast<std::int64_t>(whole) + (magnitude - whole >= 0.5L ? 1 : 0);
  return product < 0 ? -rounded : rounded;
}

float reference_float(std::int64_t steps, std::int64_t n) {
  return static_cast<float>(static_cast<long double>(steps) / static_cast<long double>(n));
}

bool same_bits(float a, float b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

}  // namespace

TEST_GROUP(IntegerScaling){};

TEST(IntegerScaling, EveryScaledSignalOfTheTableHasAnExactIntegerScale) {
  int scaled = 0;
  for (const Message& m : kMessages) {
    for (const Signal& s : m.signals) {
      if (s.kind == SignalKind::Float32) {
        continue;
      }
      const IntegerScale k = integer_scale(s);
      CHECK_TEXT(k.exact, (std::string(m.name) + "." + std::string(s.name)).c_str());
      DOUBLES_EQUAL(1.0, s.factor * static_cast<double>(k.steps_per_unit), 1e-12);
      DOUBLES_EQUAL(s.offset * static_cast<double>(k.steps_per_unit),
                    static_cast<double>(k.offset_steps), 1e-9);
      ++scaled;
    }
  }
  CHECK(scaled > 30);
  // A factor whose inverse is not whole is not exact (so a new signal like it is caught).
  Signal odd{};
  odd.kind = SignalKind::Unsigned;
  odd.factor = 0.003;  // 333.3 steps per unit
  CHECK_FALSE(integer_scale(odd).exact);
  odd.factor = 0.001;
  odd.offset = 0.0005;  // half a step
  CHECK_FALSE(integer_scale(odd).exact);
  odd.offset = -10.0;
  CHECK_TRUE(integer_scale(odd).exact);
}

TEST(IntegerScaling, StepsOfAFloatAreTheExactProductRoundedHalfAway) {
  std::mt19937 random(7);
  const std::int64_t scales[] = {1, 10, 100, 1000, 5000, 10000, 10000000};
  long checked = 0;
  for (const std::int64_t n : scales) {
    const double limit = 1.0e18 / static_cast<double>(n);  // |x n| < 2^60
    std::uniform_real_distribution<double> exponent(-30.0, std::log10(limit < 1e9 ? limit : 1e9));
    for (int i = 0; i < 200000; ++i) {
      float x = static_cast<float>(std::pow(10.0, exponent(random)));
      x = (random() & 1u) != 0 ? -x : x;
      LONGLONGS_EQUAL(reference_steps(x, n), scaled_steps(x, n));
      ++checked;
    }
    // Exact halves and their neighbours: k + 0.5 steps, one ulp either side.
    for (std::int64_t k = -2000; k <= 2000; ++k) {
      const float half =
          static_cast<float>((static_cast<double>(k) + 0.5) / static_cast<double>(n));
      for (const float x : {half, std::nextafter(half, 1e30f), std::nextafter(half, -1e30f)}) {
        LONGLONGS_EQUAL(reference_steps(x, n), scaled_steps(x, n));
        ++checked;
      }
    }
  }
  LONGLONGS_EQUAL(0, scaled_steps(0.0f, 1000));
  LONGLONGS_EQUAL(0, scaled_steps(-0.0f, 1000));
  LONGLONGS_EQUAL(0, scaled_steps(std::numeric_limits<float>::denorm_min(), 10000000));
  LONGLONGS_EQUAL(1, scaled_steps(0.0005f, 1000));  // 0.0005f is a hair above 0.0005
  LONGLONGS_EQUAL(-2, scaled_steps(-1.5f, 1));      // half away from zero
  CHECK(checked > 1000000);
}

TEST(IntegerScaling, AnOffsetIsTakenBeforeRoundingSoTiesGoAwayFromZeroInSteps) {
  // The depth-like signals: raw 0 at -10 or -1000 units. A tie rounds away from zero of
  // the steps, not of x: where the offset flips the sign (x in (0, 10) for an offset of
  // +10 units) the two differ, and the double codec rounded in steps.
  std::mt19937 random(5);
  const std::int64_t scales[] = {1, 10, 1000, 10000, 10000000};
  const std::int64_t offsets_units[] = {0, -10, -1000, 10, 1000};
  long checked = 0;
  for (const std::int64_t n : scales) {
    for (const std::int64_t units : offsets_units) {
      const std::int64_t offset = units * n;
      std::uniform_real_distribution<float> value(-2000.0f, 2000.0f);
      for (int i = 0; i < 20000; ++i) {
        const float x = value(random);
        LONGLONGS_EQUAL(reference_steps(x, n, offset), scaled_steps(x, n, offset));
        ++checked;
      }
      // Halves around the offset's zero, where x and the steps have opposite signs.
      for (std::int64_t k = -300; k <= 300; ++k) {
        const float half =
            static_cast<float>((static_cast<double>(offset + k) + 0.5) / static_cast<double>(n));
        for (const float x : {half, std::nextafter(half, 1e30f), std::nextafter(half, -1e30f)}) {
          LONGLONGS_EQUAL(reference_steps(x, n, offset), scaled_steps(x, n, offset));
          ++checked;
        }
      }
    }
  }
  // 2.5 units above an offset of -10: 12.5 steps, away from zero to 13 (not 2.5 -> 3 - 10).
  LONGLONGS_EQUAL(13, scaled_steps(2.5f, 1, -10));
  LONGLONGS_EQUAL(-8, scaled_steps(2.5f, 1, 10));  // -7.5 steps -> -8
  LONGLONGS_EQUAL(10, scaled_steps(0.0f, 1000, -10));
  LONGLONGS_EQUAL(10, scaled_steps(-0.0f, 1000, -10));
  CHECK(checked > 500000);
}

TEST(IntegerScaling, AFloatOfStepsIsTheNearestFloatToTheQuotient) {
  std::mt19937_64 random(11);
  // 1000000: the node's microseconds to seconds; the huge ones: its clock after years.
  const std::int64_t scales[] = {1, 10, 100, 1000, 5000, 10000, 1000000, 10000000};
  for (const std::int64_t n : scales) {
    std::uniform_int_distribution<std::int64_t> wide(-(std::int64_t{1} << 39),
                                                     std::int64_t{1} << 39);
    std::uniform_int_distribution<std::int64_t> huge(-(std::int64_t{1} << 61),
                                                     std::int64_t{1} << 61);
    std::uniform_int_distribution<std::int64_t> small(-100000, 100000);
    for (int i = 0; i < 300000; ++i) {
      const std::int64_t steps =
          (i % 3 == 0) ? wide(random) : ((i % 3 == 1) ? small(random) : huge(random));
      const float got = steps_to_float(steps, n);
      CHECK_TEXT(same_bits(reference_float(steps, n), got),
                 (std::to_string(steps) + " / " + std::to_string(n)).c_str());
    }
  }
  // Ties to even: 2^24 + 1 over 1 lies halfway between two floats.
  CHECK(same_bits(16777216.0f, steps_to_float(16777217, 1)));
  CHECK(same_bits(16777220.0f, steps_to_float(16777219, 1)));
  CHECK(same_bits(0.0f, steps_to_float(0, 1000)));
  CHECK(same_bits(-0.001f, steps_to_float(-1, 1000)));
}

TEST(IntegerScaling, TodaysDoubleScalingAgreesAlmostEverywhere) {
  // The codec's double path until session 16, (x - offset) / factor rounded: what the
  // integer path replaced. They may differ where the double division by 0.001 is not exact
  // and the product lands within its rounding of a half step; count it (held to "rare").
  std::mt19937 random(3);
  std::uniform_real_distribution<float> value(-1000.0f, 1000.0f);
  int differ = 0;
  const int total = 200000;
  for (int i = 0; i < total; ++i) {
    const float x = value(random);
    const std::int64_t by_double = round_to_int(static_cast<double>(x) / 0.001);
    differ += by_double != scaled_steps(x, 1000) ? 1 : 0;
  }
  CHECK(differ * 1000 < total);  // under 0.1 %
}
