// Keyed random numbers: a published value, reproducibility by key, and the statistics.
#include <cmath>
#include <cstdint>

#include "host_sim/uncertainty/keyed_random.hpp"

#include <CppUTest/TestHarness.h>

using namespace auv::sim::rng;

TEST_GROUP(KeyedRandom){};

TEST(KeyedRandom, MixerIsSplitMix64) {
  // SplitMix64's first output from state 0 (Steele, Lea, Flood 2014; Vigna's reference code).
  CHECK_EQUAL(0xE220A8397B1DCDAFull, mix64(0));
}

TEST(KeyedRandom, SameKeySameValueOtherKeyOtherValue) {
  const KeyedStream a({1, 2, 3});
  const KeyedStream b({1, 2, 3});
  const KeyedStream c({1, 2, 4});
  CHECK_EQUAL(a.bits(17), b.bits(17));
  CHECK(a.bits(17) != c.bits(17));
  CHECK(a.bits(17) != a.bits(18));
  CHECK(a.sub(name_code("north")).bits(0) != a.sub(name_code("east")).bits(0));
  DOUBLES_EQUAL(a.normal(5), b.normal(5), 0.0);
}

TEST(KeyedRandom, KeyOrderMatters) {
  CHECK(hash_key({1, 2}) != hash_key({2, 1}));
}

TEST(KeyedRandom, UniformHasTheMomentsOfU01) {
  const KeyedStream s({42});
  const int n = 200000;
  double sum = 0, sum2 = 0, lo = 1, hi = 0;
  for (int i = 0; i < n; ++i) {
    const double u = s.uniform(static_cast<std::uint64_t>(i));
    sum += u;
    sum2 += u * u;
    lo = std::fmin(lo, u);
    hi = std::fmax(hi, u);
  }
  const double mean = sum / n, var = sum2 / n - mean * mean;
  DOUBLES_EQUAL(0.5, mean, 4 * std::sqrt(1.0 / 12 / n));
  DOUBLES_EQUAL(1.0 / 12.0, var, 0.002);
  CHECK(lo >= 0.0 && hi < 1.0);
}

TEST(KeyedRandom, NormalHasMeanZeroSigmaOneAndGaussianTails) {
  const KeyedStream s({7, 9});
  const int n = 200000;
  double sum = 0, sum2 = 0;
  int beyond2 = 0;
  for (int i = 0; i < n; ++i) {
    const double x = s.normal(static_cast<std::uint64_t>(i));
    sum += x;
    sum2 += x * x;
    beyond2 += std::fabs(x) > 2.0;
  }
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  DOUBLES_EQUAL(0.0, mean, 4.0 / std::sqrt(n));
  DOUBLES_EQUAL(1.0, sd, 0.01);
  // P(|x| > 2) = 4.55 %; binomial sigma at n = 2e5 is 0.047 %.
  DOUBLES_EQUAL(0.0455, static_cast<double>(beyond2) / n, 0.002);
}
