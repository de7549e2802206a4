// Maths facade: angle wrapping into (-pi, pi], guarded division.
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
