// CommandFilter: first-order lag with a consistent derivative (dynamic surface control).
#include <CppUTest/TestHarness.h>

#include <cmath>

#include "firmware/core/control/command_filter.hpp"

using auv::core::R;
using auv::core::Real;
using auv::core::control::CommandFilter;

TEST_GROUP(CommandFilter){};

TEST(CommandFilter, FirstSampleStartsOnTheInputWithoutARateKick) {
  CommandFilter f(R(0.2));
  const auto out = f.update(R(3), R(0.1));
  DOUBLES_EQUAL(3.0, out.value, 0.0);
  DOUBLES_EQUAL(0.0, out.rate, 0.0);
}

TEST(CommandFilter, StepIsFollowedWithTheBackwardEulerFactor) {
  // alpha_f(k+1) = (tau alpha_f + dt alpha) / (tau + dt): 1/3 of the step per 0.1 s at tau 0.2.
  CommandFilter f(R(0.2));
  (void)f.update(R(0), R(0.1));
  const auto out = f.update(R(1), R(0.1));
  DOUBLES_EQUAL(1.0 / 3.0, out.value, 1e-6);
  DOUBLES_EQUAL((1.0 - 1.0 / 3.0) / 0.2, out.rate, 1e-5);  // rate = (alpha - alpha_f) / tau
}

TEST(CommandFilter, ConvergesToAConstantInput) {
  CommandFilter f(R(0.2));
  (void)f.update(R(0), R(0.1));
  CommandFilter::Output out{};
  for (int k = 0; k < 100; ++k)
    out = f.update(R(2), R(0.1));
  DOUBLES_EQUAL(2.0, out.value, 1e-5);
  DOUBLES_EQUAL(0.0, out.rate, 1e-4);
}

TEST(CommandFilter, RateOfARampConvergesToTheSlopeWithLagTau) {
  // For alpha = a t the discrete filter settles at rate a and lag a tau (exactly, in steady
  // state: alpha - alpha_f = tau * rate).
  CommandFilter f(R(0.2));
  const Real slope = R(0.5);
  CommandFilter::Output out{};
  Real input = R(0);
  for (int k = 0; k <= 200; ++k) {
    input = slope * R(0.1) * static_cast<Real>(k);
    out = f.update(input, R(0.1));
  }
  DOUBLES_EQUAL(0.5, out.rate, 1e-4);
  DOUBLES_EQUAL(0.5 * 0.2, input - out.value, 1e-4);
}

TEST(CommandFilter, ResetRestartsOnTheNextInput) {
  CommandFilter f(R(0.2));
  (void)f.update(R(0), R(0.1));
  (void)f.update(R(5), R(0.1));
  f.reset();
  CHECK_FALSE(f.started());
  const auto out = f.update(R(-1), R(0.1));
  DOUBLES_EQUAL(-1.0, out.value, 0.0);
  DOUBLES_EQUAL(0.0, out.rate, 0.0);
}

TEST(CommandFilter, NonPositiveTimeConstantActsAsOnePeriod) {
  CommandFilter f(R(0));
  (void)f.update(R(0), R(0.1));
  const auto out = f.update(R(1), R(0.1));
  DOUBLES_EQUAL(0.5, out.value, 1e-6);  // tau = dt: half the step
}
