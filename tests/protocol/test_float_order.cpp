// protocol/float_order.hpp: the integer comparisons answer what the float comparisons do,
// on the special values (NaN of both signs, +-0, +-inf, the subnormals, FLT_MAX) against
// each other and on millions of random bit patterns.
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "firmware/protocol/float_order.hpp"

// After the standard headers: CppUTest's leak checks redefine new.
#include <CppUTest/TestHarness.h>

using namespace auv::protocol;

namespace {

std::vector<float> special_values() {
  using L = std::numeric_limits<float>;
  std::vector<float> v{0.0f,
                       -0.0f,
                       1.0f,
                       -1.0f,
                       L::infinity(),
                       -L::infinity(),
                       L::quiet_NaN(),
                       -L::quiet_NaN(),
                       L::max(),
                       L::lowest(),
                       L::min(),
                       -L::min(),
                       L::denorm_min(),
                       -L::denorm_min(),
                       0.5f,
                       1e6f,
                       -1e6f,
                       3.1416f,
                       86400.0f,
                       2.0f};
  // The neighbours of each, both ways, and NaNs with other payloads.
  const std::size_t n = v.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isnan(v[i])) {
      v.push_back(std::nextafter(v[i], L::infinity()));
      v.push_back(std::nextafter(v[i], -L::infinity()));
    }
  }
  v.push_back(std::bit_cast<float>(0x7F80'0001u));
  v.push_back(std::bit_cast<float>(0xFFFF'FFFFu));
  return v;
}

// Compares one pair; counts the disagreements (a volatile keeps the compiler from folding
// the float comparisons into the integer ones).
int disagreements(float a, float b) {
  volatile float va = a;
  volatile float vb = b;
  const float x = va;
  const float y = vb;
  int bad = 0;
  bad += float_less(x, y) != (x < y) ? 1 : 0;
  bad += float_less_equal(x, y) != (x <= y) ? 1 : 0;
  bad += float_equal(x, y) != (x == y) ? 1 : 0;
  bad += is_nan(x) != std::isnan(x) ? 1 : 0;
  bad += is_finite_float(x) != std::isfinite(x) ? 1 : 0;
  return bad;
}

}  // namespace

TEST_GROUP(FloatOrder){};

TEST(FloatOrder, SpecialValuesAgainstEachOther) {
  const std::vector<float> v = special_values();
  int bad = 0;
  for (const float a : v) {
    for (const float b : v) {
      bad += disagreements(a, b);
    }
  }
  LONGS_EQUAL(0, bad);
  CHECK(float_equal(0.0f, -0.0f));
  CHECK_FALSE(float_less(-0.0f, 0.0f));
  CHECK_FALSE(float_equal(std::numeric_limits<float>::quiet_NaN(),
                          std::numeric_limits<float>::quiet_NaN()));
}

TEST(FloatOrder, RandomBitPatterns) {
  std::mt19937 rng(20261224);
  int bad = 0;
  for (int i = 0; i < 4'000'000; ++i) {
    const float a = std::bit_cast<float>(static_cast<std::uint32_t>(rng()));
    // Half the pairs close to each other (the same exponent), where an order slip shows.
    const std::uint32_t near = std::bit_cast<std::uint32_t>(a) ^ (rng() & 0xFFu);
    const float b = (i % 2 == 0) ? std::bit_cast<float>(static_cast<std::uint32_t>(rng()))
                                 : std::bit_cast<float>(near);
    bad += disagreements(a, b);
  }
  LONGS_EQUAL(0, bad);
}
