// Open-loop manoeuvres: validation messages, sampling, the fin window, the zigzag rule.
#include <cmath>
#include <numbers>
#include <vector>

#include "host_sim/maneuver/maneuver.hpp"

// CppUTest last: its leak-detection macros redefine new.
#include <CppUTest/TestHarness.h>

using namespace auv::sim;

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;

ManeuverSpec basic_spec() {
  ManeuverSpec s;
  s.rpm = 1200.0;
  s.duration_s = 20.0;
  return s;
}

bool mentions(const std::string& message, const char* word) {
  return message.find(word) != std::string::npos;
}
}  // namespace

TEST_GROUP(Maneuver){};

TEST(Maneuver, ValidSpecHasNoProblem) {
  STRCMP_EQUAL("", validate(basic_spec()).c_str());
}

TEST(Maneuver, ValidationNamesTheBadOption) {
  ManeuverSpec s = basic_spec();
  s.duration_s = 0.0;
  CHECK(mentions(validate(s), "--duration-s"));
  s = basic_spec();
  s.rpm = 2451.0;
  CHECK(mentions(validate(s), "--rpm"));
  s = basic_spec();
  s.prop_limit_rpm = kStockPropLimitRpm;
  s.rpm = 1600.0;
  CHECK(mentions(validate(s), "1500"));
  s = basic_spec();
  s.rudder_deg = 25.0;
  CHECK(mentions(validate(s), "--rudder-deg"));
  s = basic_spec();
  s.from_s = 10.0;
  s.until_s = 5.0;
  CHECK(mentions(validate(s), "--until-s"));
  s = basic_spec();
  s.zigzag_deg = 10.0;
  s.rudder_deg = 5.0;
  CHECK(mentions(validate(s), "exclude"));
  s = basic_spec();
  s.depth_m = -1.0;
  CHECK(mentions(validate(s), "--depth-m"));
  s = basic_spec();
  s.step_s = 0.03;
  CHECK(mentions(validate(s), "--step-s"));
  s = basic_spec();
  s.current.speed_mps = -0.1;
  CHECK(mentions(validate(s), "--current-mps"));
}

TEST(Maneuver, SamplesAtTenHertzIncludingBothEnds) {
  std::vector<double> times;
  const ManeuverResult r =
      run_maneuver(basic_spec(), [&](const PlantState& s, bool) { times.push_back(s.time_s); });
  LONGS_EQUAL(201, r.samples);
  LONGS_EQUAL(201, static_cast<long>(times.size()));
  DOUBLES_EQUAL(0.0, times.front(), 1e-12);
  DOUBLES_EQUAL(20.0, times.back(), 1e-9);
  DOUBLES_EQUAL(0.1, times[1], 1e-12);
}

TEST(Maneuver, FinsHoldTheirValueOnlyInsideTheWindow) {
  ManeuverSpec s = basic_spec();
  s.rudder_deg = 10.0;
  s.from_s = 5.0;
  s.until_s = 10.0;
  std::vector<double> rudder;
  run_maneuver(s, [&](const PlantState& st, bool) { rudder.push_back(st.act.rudder_rad); });
  DOUBLES_EQUAL(0.0, rudder[50], 1e-12);               // t = 5.0: command just starts
  CHECK(rudder[51] > 0.0);                             // moving towards +10 deg
  DOUBLES_EQUAL(10.0 * kDeg, rudder[99], 0.2 * kDeg);  // t = 9.9: settled
  CHECK(rudder[120] < 0.5 * kDeg);                     // back to zero after T1
}

TEST(Maneuver, StartsAtRestAtTheRequestedDepthHeadingNorth) {
  ManeuverSpec s = basic_spec();
  s.depth_m = 42.0;
  bool first = true;
  run_maneuver(s, [&](const PlantState& st, bool) {
    if (first) {
      CHECK(st.nu.norm() == 0.0);
      DOUBLES_EQUAL(42.0, st.eta(2), 0.0);
      DOUBLES_EQUAL(0.0, st.eta(5), 0.0);
      first = false;
    }
  });
}

TEST(Maneuver, ZigzagRuleFlipsAtTheAmplitudeOnAlternateSides) {
  ZigzagRule rule(10.0 * kDeg, 0.0);
  DOUBLES_EQUAL(10.0 * kDeg, rule.rudder_rad(0.0), 1e-12);
  DOUBLES_EQUAL(10.0 * kDeg, rule.rudder_rad(-9.9 * kDeg), 1e-12);
  DOUBLES_EQUAL(-10.0 * kDeg, rule.rudder_rad(-10.01 * kDeg), 1e-12);  // first flip
  DOUBLES_EQUAL(-10.0 * kDeg, rule.rudder_rad(-14.0 * kDeg), 1e-12);   // overshoot: no flip
  DOUBLES_EQUAL(-10.0 * kDeg, rule.rudder_rad(9.0 * kDeg), 1e-12);
  DOUBLES_EQUAL(10.0 * kDeg, rule.rudder_rad(10.5 * kDeg), 1e-12);  // second flip
  DOUBLES_EQUAL(10.0 * kDeg, rule.rudder_rad(12.0 * kDeg), 1e-12);
}

TEST(Maneuver, ZigzagRuleWrapsAroundNorth) {
  ZigzagRule rule(20.0 * kDeg, 175.0 * kDeg);
  DOUBLES_EQUAL(20.0 * kDeg, rule.rudder_rad(-170.0 * kDeg), 1e-12);   // +15 deg change
  DOUBLES_EQUAL(-20.0 * kDeg, rule.rudder_rad(-164.9 * kDeg), 1e-12);  // +20.1 deg change
}

TEST(Maneuver, ZigzagManoeuvreOscillatesAboutTheInitialHeading) {
  ManeuverSpec s = basic_spec();
  s.rpm = 1432.4;
  s.duration_s = 200.0;
  s.from_s = 30.0;
  s.zigzag_deg = 20.0;
  int flips = 0;
  double last = 0.0;
  double max_abs_heading = 0.0;
  run_maneuver(s, [&](const PlantState& st, bool) {
    const double sign = st.act.rudder_rad > 1e-3 ? 1.0 : (st.act.rudder_rad < -1e-3 ? -1.0 : 0.0);
    if (sign != 0.0 && last != 0.0 && sign != last)
      ++flips;
    if (sign != 0.0)
      last = sign;
    max_abs_heading = std::max(max_abs_heading, std::fabs(st.eta(5)));
  });
  CHECK(flips >= 3);
  CHECK(max_abs_heading > 20.0 * kDeg);  // overshoots past the switching heading
  CHECK(max_abs_heading < 60.0 * kDeg);
}

TEST(Maneuver, SurfacingIsReported) {
  ManeuverSpec s = basic_spec();
  s.rpm = 2000.0;
  s.depth_m = 1.0;
  s.stern_deg = -20.0;
  s.from_s = 10.0;
  s.duration_s = 60.0;
  bool flagged = false;
  const ManeuverResult r =
      run_maneuver(s, [&](const PlantState&, bool surfaced) { flagged |= surfaced; });
  CHECK(r.surfaced);
  CHECK(flagged);
  CHECK(r.first_surfaced_time_s > 10.0);
}
