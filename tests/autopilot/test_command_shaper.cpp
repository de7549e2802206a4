// CommandShaper: amplitude limits, slew limits, flags.
#include "firmware/core/autopilot/command_shaper.hpp"

// CppUTest last: its leak-detection macros redefine new.
#include <CppUTest/TestHarness.h>

using namespace auv::core;

TEST_GROUP(CommandShaper) {
  CommandShaper shaper;
  void setup() override {
    CommandLimits l;
    l.fin_limit_rad = R(0.35);
    l.fin_rate_limit_rps = R(0.5);
    l.rpm_limit = R(2000);
    l.rpm_rate_limit_per_s = R(1000);
    shaper.configure(l);
    shaper.reset(ActuatorCommand{});
  }
};

TEST(CommandShaper, SmallChangesPassUnchanged) {
  const ShapedCommand s = shaper.shape({R(50), R(60), R(0.02), R(-0.03)}, R(0.1));
  DOUBLES_EQUAL(50.0, s.command.rpm_port, 0.0);
  DOUBLES_EQUAL(60.0, s.command.rpm_stbd, 0.0);
  DOUBLES_EQUAL(0.02, s.command.rudder_rad, 1e-7);
  DOUBLES_EQUAL(-0.03, s.command.stern_rad, 1e-7);
  CHECK_FALSE(s.rudder_limited || s.stern_limited || s.rpm_limited);
}

TEST(CommandShaper, FinsSlewAtTheRateLimitThenStopAtTheAmplitude) {
  // 0.5 rad/s over 0.1 s = 0.05 rad per tick; the 0.35 rad limit is reached on tick 7.
  ShapedCommand s{};
  for (int k = 1; k <= 10; ++k) {
    s = shaper.shape({R(0), R(0), R(1.0), R(-1.0)}, R(0.1));
    const double expected = k < 7 ? 0.05 * k : 0.35;
    DOUBLES_EQUAL(expected, s.command.rudder_rad, 1e-6);
    DOUBLES_EQUAL(-expected, s.command.stern_rad, 1e-6);
    CHECK_TRUE(s.rudder_limited);
    CHECK_TRUE(s.stern_limited);
  }
}

TEST(CommandShaper, PropellersRampAndSaturate) {
  ShapedCommand s{};
  for (int k = 0; k < 30; ++k)
    s = shaper.shape({R(5000), R(-5000), R(0), R(0)}, R(0.1));
  DOUBLES_EQUAL(2000.0, s.command.rpm_port, 0.0);
  DOUBLES_EQUAL(-2000.0, s.command.rpm_stbd, 0.0);
  CHECK_TRUE(s.rpm_limited);
  shaper.reset(ActuatorCommand{});
  s = shaper.shape({R(5000), R(0), R(0), R(0)}, R(0.1));
  DOUBLES_EQUAL(100.0, s.command.rpm_port, 1e-3);  // 1000 rpm/s x 0.1 s
}

TEST(CommandShaper, ResetStartsTheSlewFromTheGivenCommand) {
  shaper.reset(ActuatorCommand{R(0), R(0), R(0.3), R(0)});
  const ShapedCommand s = shaper.shape({R(0), R(0), R(-0.3), R(0)}, R(0.1));
  DOUBLES_EQUAL(0.25, s.command.rudder_rad, 1e-6);
}
