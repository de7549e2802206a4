// LowPassGain: 1 - exp(-dt / tau), taken again whenever tau or dt changes.
#include <cmath>

#include "firmware/core/low_pass_gain.hpp"

// CppUTest last: its leak-detection macros redefine new.
#include <CppUTest/TestHarness.h>

using auv::core::LowPassGain;
using auv::core::R;

TEST_GROUP(LowPassGain){};

TEST(LowPassGain, IsTheExactDiscretisationsGainForEachPairGiven) {
  LowPassGain gain;
  DOUBLES_EQUAL(1.0 - std::exp(-0.1 / 1.0), gain(R(1), R(0.1)), 1e-7);
  DOUBLES_EQUAL(1.0 - std::exp(-0.1 / 1.0), gain(R(1), R(0.1)), 1e-7);      // kept
  DOUBLES_EQUAL(1.0 - std::exp(-0.1 / 0.5), gain(R(0.5), R(0.1)), 1e-7);    // tau changed
  DOUBLES_EQUAL(1.0 - std::exp(-0.01 / 0.5), gain(R(0.5), R(0.01)), 1e-7);  // dt changed
  DOUBLES_EQUAL(1.0 - std::exp(-0.1 / 1.0), gain(R(1), R(0.1)), 1e-7);      // and back
}

TEST(LowPassGain, NoFilterWithoutATimeConstantOrAStep) {
  LowPassGain gain;
  DOUBLES_EQUAL(1.0, gain(R(0), R(0.1)), 0.0);
  DOUBLES_EQUAL(1.0, gain(R(1), R(0)), 0.0);
  DOUBLES_EQUAL(1.0, gain(R(-1), R(0.1)), 0.0);
  // The first call is computed even for the pair a default state would hold.
  LowPassGain fresh;
  DOUBLES_EQUAL(1.0, fresh(R(0), R(0)), 0.0);
}
