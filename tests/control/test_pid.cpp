// Pid: the three terms, output limits, integral limit, conditional-integration anti-windup.
#include <CppUTest/TestHarness.h>

#include "firmware/core/control/pid.hpp"

using auv::core::R;
using auv::core::Real;
using namespace auv::core::control;

namespace {
PidConfig gains(Real kp, Real ki, Real kd) {
  PidConfig c;
  c.kp = kp;
  c.ki = ki;
  c.kd = kd;
  c.integral_limit = R(5);
  c.output_min = R(-1);
  c.output_max = R(1);
  return c;
}
}  // namespace

TEST_GROUP(Pid){};

TEST(Pid, SumsFeedforwardProportionalIntegralAndDerivative) {
  Pid pid(gains(R(0.5), R(2), R(0.1)));
  // I = ki e dt = 2 * 0.2 * 0.1 = 0.04; out = 0.05 + 0.1 + 0.04 + 0.1 * 0.3 = 0.22.
  DOUBLES_EQUAL(0.22, pid.update(R(0.2), R(0.3), R(0.05), R(0.1)), 1e-6);
  DOUBLES_EQUAL(0.04, pid.state().integral, 1e-6);
}

TEST(Pid, OutputIsClampedAndFlagged) {
  Pid pid(gains(R(10), R(0), R(0)));
  DOUBLES_EQUAL(1.0, pid.update(R(1), R(0), R(0), R(0.1)), 0.0);
  CHECK(pid.state().saturated);
  DOUBLES_EQUAL(10.0, pid.state().output_unsat, 1e-6);
  DOUBLES_EQUAL(-1.0, pid.update(R(-1), R(0), R(0), R(0.1)), 0.0);
}

TEST(Pid, IntegratorHoldsWhileSaturatedInTheSameDirection) {
  Pid pid(gains(R(0.5), R(1), R(0)));
  for (int k = 0; k < 200; ++k)
    (void)pid.update(R(1), R(0), R(0), R(0.1));
  // Without anti-windup I would be 20 (clamped to 5); with it I stops where the output
  // reaches the limit: kp e + I <= 1, so I <= 0.5 + one step (0.1).
  CHECK(pid.state().integral <= 0.5 + 0.1 + 1e-6);
  CHECK_FALSE(pid.state().integrating);
}

TEST(Pid, IntegratorUnwindsAsSoonAsTheErrorReverses) {
  Pid pid(gains(R(0.5), R(1), R(0)));
  for (int k = 0; k < 200; ++k)
    (void)pid.update(R(1), R(0), R(0), R(0.1));
  const Real before = pid.state().integral;
  (void)pid.update(R(-0.1), R(0), R(0), R(0.1));
  CHECK(pid.state().integrating);
  DOUBLES_EQUAL(before - 0.01, pid.state().integral, 1e-6);
}

TEST(Pid, IntegratorMayUnwindWhileStillSaturated) {
  // A large feedforward keeps the output at the limit; a negative error must still be
  // allowed to reduce a positive integral.
  Pid pid(gains(R(0), R(1), R(0)));
  for (int k = 0; k < 5; ++k)
    (void)pid.update(R(1), R(0), R(0), R(0.1));
  const Real before = pid.state().integral;  // 0.5
  (void)pid.update(R(-1), R(0), R(3), R(0.1));
  CHECK(pid.state().saturated);
  DOUBLES_EQUAL(before - 0.1, pid.state().integral, 1e-6);
}

TEST(Pid, IntegralIsLimited) {
  PidConfig c = gains(R(0), R(1), R(0));
  c.integral_limit = R(0.3);
  c.output_min = R(-100);
  c.output_max = R(100);
  Pid pid(c);
  for (int k = 0; k < 100; ++k)
    (void)pid.update(R(1), R(0), R(0), R(0.1));
  DOUBLES_EQUAL(0.3, pid.state().integral, 1e-6);
}

TEST(Pid, ResetClearsTheIntegral) {
  Pid pid(gains(R(0), R(1), R(0)));
  (void)pid.update(R(1), R(0), R(0), R(0.1));
  pid.reset();
  DOUBLES_EQUAL(0.0, pid.state().integral, 0.0);
}

TEST(Pid, RejectsNegativeGainsAndEmptyLimits) {
  Pid pid;
  CHECK(pid.configure(gains(R(-1), R(0), R(0))) == ConfigError::kBadGain);
  PidConfig c = gains(R(1), R(0), R(0));
  c.output_min = R(1);
  CHECK(pid.configure(c) == ConfigError::kBadLimit);
  CHECK_FALSE(pid.configured());
}
