// firmware/node/node_real.hpp in the fixed build: the node's integer conversions between the
// wire's floats and integers and the core's Q formats, against exact references (double
// holds every Q15.16 / Q23.8 / Q5.26 value and every ratio below exactly or to 2^-53).
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>

#include "firmware/node/node_real.hpp"
#include "firmware/node/seconds.hpp"

// After the standard headers: CppUTest's leak checks redefine new.
#include <CppUTest/TestHarness.h>

namespace fixed = auv::core::fixed;
namespace node = auv::node;

namespace {

// The float nearest to raw 2^-frac (ties to even): double holds raw 2^-frac exactly, and
// its rounding to float is then the single correct one.
template <int kFrac>
float reference_float(std::int32_t raw) {
  return static_cast<float>(std::ldexp(static_cast<double>(raw), -kFrac));
}

template <int kFrac>
int float_mismatches(std::int32_t raw) {
  const float got = node::float_of(fixed::Q<kFrac>::from_raw(raw));
  return std::bit_cast<std::uint32_t>(got) ==
                 std::bit_cast<std::uint32_t>(reference_float<kFrac>(raw))
             ? 0
             : 1;
}

// round_half_away(value 2^frac / divisor), saturated to the raw range, by long double.
template <int kFrac>
std::int32_t reference_ratio(std::int64_t value, std::int64_t divisor) {
  const long double exact =
      std::ldexp(static_cast<long double>(value), kFrac) / static_cast<long double>(divisor);
  const long double rounded = exact < 0 ? -std::floor(-exact + 0.5L) : std::floor(exact + 0.5L);
  const long double max = static_cast<long double>(fixed::kMaxRaw);
  if (rounded > max) {
    return fixed::kMaxRaw;
  }
  if (rounded < -max) {
    return fixed::kMinRaw;
  }
  return static_cast<std::int32_t>(rounded);
}

}  // namespace

TEST_GROUP(NodeReal){};

TEST(NodeReal, QToFloatIsTheNearestFloat) {
  int bad = 0;
  // Every raw value near zero, around every power of two (where the rounding changes), the
  // ends, and random ones, in each of the formats the node sends.
  for (std::int32_t raw = -70000; raw <= 70000; ++raw) {
    bad += float_mismatches<16>(raw) + float_mismatches<8>(raw) + float_mismatches<26>(raw);
  }
  for (int bit = 0; bit < 31; ++bit) {
    const std::int64_t p = std::int64_t{1} << bit;
    for (std::int64_t d = -3; d <= 3; ++d) {
      for (const std::int64_t v : {p + d, -(p + d)}) {
        if (v > fixed::kMinRaw - 1 && v <= fixed::kMaxRaw) {
          const auto raw = static_cast<std::int32_t>(v);
          bad += float_mismatches<16>(raw) + float_mismatches<8>(raw) + float_mismatches<26>(raw);
        }
      }
    }
  }
  bad += float_mismatches<16>(fixed::kMaxRaw) + float_mismatches<16>(fixed::kMinRaw);
  std::mt19937 rng(1224);
  for (int i = 0; i < 2'000'000; ++i) {
    const auto raw = static_cast<std::int32_t>(rng());
    if (raw >= fixed::kMinRaw) {
      bad += float_mismatches<16>(raw) + float_mismatches<8>(raw);
    }
  }
  LONGS_EQUAL(0, bad);
  CHECK(std::bit_cast<std::uint32_t>(node::float_of(fixed::Q<16>::from_raw(0))) == 0u);
}

TEST(NodeReal, WholeNumbersAsFloats) {
  for (std::int32_t n = -20'000'000; n <= 20'000'000; n += 997) {
    CHECK(node::float_of_whole(n) == static_cast<float>(n));
  }
  CHECK(node::float_of_whole(0) == 0.0f);
  CHECK(node::float_of_whole(1000) == 1000.0f);
}

TEST(NodeReal, UnitCountsAreRoundedOnce) {
  int bad = 0;
  std::mt19937_64 rng(2412);
  for (int i = 0; i < 1'000'000; ++i) {
    // Centimetres within the wire's 1,000 km (1e8), the millimetres and microseconds of a
    // mission's week.
    const auto cm = static_cast<std::int64_t>(rng() % 200'000'001) - 100'000'000;
    const auto us = static_cast<std::int64_t>(rng() % 604'800'000'000);
    bad += node::from_cm(cm).raw() == reference_ratio<16>(cm, 100) ? 0 : 1;
    bad += node::from_mm(cm).raw() == reference_ratio<16>(cm, 1000) ? 0 : 1;
    bad += node::from_cm<auv::core::LargeReal>(cm).raw() == reference_ratio<8>(cm, 100) ? 0 : 1;
    bad += node::from_micro<auv::core::LargeReal>(us).raw() == reference_ratio<8>(us, 1'000'000)
               ? 0
               : 1;
    bad += node::from_micro(cm).raw() == reference_ratio<16>(cm, 1'000'000) ? 0 : 1;
  }
  LONGS_EQUAL(0, bad);
  // Halves away from zero, both signs; saturation beyond the format.
  LONGS_EQUAL(1, node::real_detail::ratio<fixed::Q<16>>(1, 131072).raw());
  LONGS_EQUAL(-1, node::real_detail::ratio<fixed::Q<16>>(-1, 131072).raw());
  LONGS_EQUAL(fixed::kMaxRaw, node::from_cm(100'000'000).raw());
  LONGS_EQUAL(fixed::kMinRaw, node::from_cm(-100'000'000).raw());
}

TEST(NodeReal, MillimetresOfAQValue) {
  for (std::int32_t raw = -300000; raw <= 300000; raw += 7) {
    const double exact = std::ldexp(static_cast<double>(raw), -16) * 1000.0;
    const double rounded = exact < 0 ? -std::floor(-exact + 0.5) : std::floor(exact + 0.5);
    LONGS_EQUAL(static_cast<long>(rounded),
                static_cast<long>(node::to_mm(fixed::Q<16>::from_raw(raw))));
  }
}

TEST(NodeReal, SecondsInTheCoresFormats) {
  LONGS_EQUAL(6553600, node::seconds_of<auv::core::Real>(100'000'000).raw());  // 100 s
  LONGS_EQUAL(fixed::kMaxRaw, node::seconds_of<auv::core::Real>(40'000'000'000).raw());
  LONGS_EQUAL(86400 * 256, node::seconds_of<auv::core::LargeReal>(86'400'000'000).raw());
}

TEST(NodeReal, WireFloatsIntoQ) {
  CHECK(node::real_of(1.5f) == auv::core::R(1.5));
  CHECK(node::real_of(-0.25f) == auv::core::R(-0.25));
  CHECK(node::real_of(std::numeric_limits<float>::quiet_NaN()) == auv::core::R(0));
  CHECK(node::real_of<auv::core::LargeReal>(1.0e6f) == auv::core::RL(1.0e6));
}
