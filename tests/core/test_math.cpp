// Maths facade: angle wrapping into (-pi, pi], guarded division, finiteness in one test.
#include <limits>

#include "firmware/core/math.hpp"

// CppUTest last: its leak-detection macros redefine new.
#include <CppUTest/TestHarness.h>

using auv::core::R;
namespace m = auv::core::math;

TEST_GROUP(CoreMath){};

TEST(CoreMath, WrapPiMapsIntoHalfOpenInterval) {
  DOUBLES_EQUAL(0.0, m::wrap_pi(R(0)), 1e-7);
  DOUBLES_EQUAL(m::kPi, m::wrap_pi(m::kPi), 1e-6);
  DOUBLES_EQUAL(m::kPi, m::wrap_pi(-m::kPi), 1e-6);
  DOUBLES_EQUAL(-3.0, m::wrap_pi(R(-3.0) + m::kTwoPi * R(3)), 1e-4);
  DOUBLES_EQUAL(3.5 - 6.28318531, m::wrap_pi(R(3.5)), 1e-5);
  DOUBLES_EQUAL(0.5, m::wrap_pi(R(0.5) - m::kTwoPi * R(5)), 1e-4);
  DOUBLES_EQUAL(-0.5, m::wrap_pi(R(-0.5) + m::kTwoPi), 1e-5);
}

TEST(CoreMath, SafeDivGuardsTinyDenominators) {
  DOUBLES_EQUAL(2.0, m::safe_div(R(4), R(2), R(1e-3), R(0)), 0.0);
  DOUBLES_EQUAL(7.0, m::safe_div(R(4), R(1e-6), R(1e-3), R(7)), 0.0);
  DOUBLES_EQUAL(-2.0, m::safe_div(R(4), R(-2), R(1e-3), R(0)), 0.0);
}

TEST(CoreMath, WrapPiReturnsAnAngleInRangeAsItIs) {
  for (const auto x : {R(0.1), R(-3.14159), R(3.1415925), R(-1e-7), R(2.5)}) {
    CHECK_EQUAL(x, m::wrap_pi(x));  // bit for bit: no remainder taken
  }
  DOUBLES_EQUAL(-m::kPi + 0.5, m::wrap_pi(m::kPi + R(0.5)), 1e-6);
}

TEST(CoreMath, AllFiniteFindsANonFiniteValueAnywhere) {
  CHECK_TRUE(m::all_finite({R(1), R(-2), R(3e38), R(-3e38), R(0)}));  // no overflow of a sum
  const float bad[] = {std::numeric_limits<float>::quiet_NaN(),
                       std::numeric_limits<float>::infinity(),
                       -std::numeric_limits<float>::infinity()};
  for (const float b : bad) {
    CHECK_FALSE(m::all_finite({b, R(1), R(2)}));
    CHECK_FALSE(m::all_finite({R(1), b, R(2)}));
    CHECK_FALSE(m::all_finite({R(1), R(2), b}));
  }
}
