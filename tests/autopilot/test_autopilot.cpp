// The autopilot step: readiness, invalid navigation, configuration all-or-nothing, and
// the signs of the commands for simple situations on a straight path.
#include <array>
#include <cmath>
#include <cstdio>

#include "firmware/core/autopilot/autopilot.hpp"
#include "firmware/core/guidance/path_segment.hpp"

// CppUTest last: its leak-detection macros redefine new.
#include <CppUTest/TestHarness.h>

using namespace auv::core;

namespace {

// A line due north at 10 m depth.
std::array<guidance::PathSegment, 1> north_line() {
  const guidance::SegmentResult r = guidance::make_line({R(0), R(0), R(10)}, {R(500), R(0), R(10)});
  CHECK(r.error == guidance::PathError::kOk);
  return {r.segment};
}

NavSample on_path(Real north_m, Real east_m, Real depth_m, Real yaw_rad) {
  NavSample n;
  n.north_m = north_m;
  n.east_m = east_m;
  n.depth_m = depth_m;
  n.yaw_rad = yaw_rad;
  n.surge_mps = R(1.8);
  n.ground_north_mps = R(1.8) * std::cos(yaw_rad);
  n.ground_east_mps = R(1.8) * std::sin(yaw_rad);
  n.valid = true;
  return n;
}

Autopilot ready(ControllerKind kind) {
  Autopilot ap;
  CHECK(ap.configure(AutopilotConfig::make(kind, GainPreset::kTuned)) == AutopilotError::kOk);
  const auto path = north_line();
  CHECK(ap.set_path(path) == AutopilotError::kOk);
  return ap;
}

}  // namespace

TEST_GROUP(Autopilot){};

TEST(Autopilot, WithoutConfigurationOrPathTheCommandIsNeutral) {
  Autopilot ap;
  AutopilotOutput out = ap.step(on_path(R(0), R(0), R(10), R(0)));
  CHECK(out.status == AutopilotStatus::kNotReady);
  DOUBLES_EQUAL(0.0, out.command.rpm_port, 0.0);
  CHECK(ap.configure(AutopilotConfig::make(ControllerKind::kAdaptive, GainPreset::kTuned)) ==
        AutopilotError::kOk);
  out = ap.step(on_path(R(0), R(0), R(10), R(0)));
  CHECK(out.status == AutopilotStatus::kNotReady);
}

TEST(Autopilot, BadConfigurationIsRefusedAndTheOldOneKept) {
  Autopilot ap = ready(ControllerKind::kAdaptive);
  AutopilotConfig bad = AutopilotConfig::make(ControllerKind::kAdaptive, GainPreset::kTuned);
  bad.period_s = R(0);
  CHECK(ap.configure(bad) == AutopilotError::kBadPeriod);
  bad = AutopilotConfig::make(ControllerKind::kAdaptive, GainPreset::kTuned);
  bad.diving.c1_per_s = R(-1);
  CHECK(ap.configure(bad) == AutopilotError::kBadDivingController);
  bad = AutopilotConfig::make(ControllerKind::kAdaptive, GainPreset::kTuned);
  bad.guidance.los.lookahead_factor = R(9);
  CHECK(ap.configure(bad) == AutopilotError::kBadGuidance);
  CHECK_TRUE(ap.ready());  // still configured, path kept
  DOUBLES_EQUAL(0.1, ap.config().period_s, 1e-7);
}

TEST(Autopilot, SetPathBeforeConfigureIsRefused) {
  Autopilot ap;
  const auto path = north_line();
  CHECK(ap.set_path(path) == AutopilotError::kNotConfigured);
}

TEST(Autopilot, StockPropellersBringTheSpeedLawLimitsDown) {
  // 1500 rpm: 2 x 4.376e-5 x 1500^2 = 196.9 N in all; a law allowed 525 N would never
  // notice the propellers saturating.
  AutopilotConfig c = AutopilotConfig::make(ControllerKind::kAdaptive, GainPreset::kTuned);
  AutopilotConfig stale = c;
  stale.propellers = control::PropellerMapConfig::nps_auv2_stock();
  Autopilot ap;
  CHECK(ap.configure(stale) == AutopilotError::kThrustAboveMap);
  c.use_propellers(control::PropellerMapConfig::nps_auv2_stock());
  DOUBLES_EQUAL(196.9, c.speed.thrust_max_n, 0.2);
  DOUBLES_EQUAL(-196.9, c.baseline_speed.pid.output_min, 0.2);
  DOUBLES_EQUAL(1500.0, c.limits.rpm_limit, 0.0);
  CHECK(ap.configure(c) == AutopilotError::kOk);
  const auto path = north_line();
  CHECK(ap.set_path(path) == AutopilotError::kOk);
  NavSample slow = on_path(R(0), R(0), R(10), R(0));
  slow.surge_mps = R(0.5);
  AutopilotOutput out{};
  for (int k = 0; k < 30; ++k)
    out = ap.step(slow);
  DOUBLES_EQUAL(1500.0, out.command.rpm_port, 1e-3);
  CHECK_TRUE(out.telemetry.thrust_saturated);
}

TEST(Autopilot, ANewPathInFlightDoesNotStepThePropellers) {
  Autopilot ap = ready(ControllerKind::kAdaptive);
  NavSample slow = on_path(R(0), R(0), R(10), R(0));
  slow.surge_mps = R(0.5);
  AutopilotOutput before{};
  for (int k = 0; k < 30; ++k)
    before = ap.step(slow);
  CHECK(before.command.rpm_port > R(2000));
  const auto path = north_line();
  CHECK(ap.set_path(path) == AutopilotError::kOk);
  const AutopilotOutput after = ap.step(slow);
  // The slew limit (2000 rpm/s) goes on from the last command: at most 200 rpm per tick.
  CHECK(std::fabs(after.command.rpm_port - before.command.rpm_port) <= R(200.01));
}

TEST(Autopilot, ASwitchInFlightKeepsTheLawsAndReferencesWhereASetPathResetsThem) {
  // Three autopilots fly the same motion (north along the line, 1.5 m to starboard, 0.2
  // m/s slow, turning back); after 30 s one switches to the same line in flight, one is
  // given it by set_path. The switch restarts only the tracking, which on the line's first
  // segment finds the same point: its commands stay those of the one left alone.
  Autopilot alone = ready(ControllerKind::kAdaptive);
  Autopilot switched = ready(ControllerKind::kAdaptive);
  Autopilot reset = ready(ControllerKind::kAdaptive);
  const auto nav = [](int k) {
    NavSample n = on_path(R(0.18) * static_cast<Real>(k), R(1.5), R(10.5), R(-0.02));
    n.surge_mps = R(1.6);
    return n;
  };
  int k = 0;
  for (; k < 300; ++k) {
    (void)alone.step(nav(k));
    (void)switched.step(nav(k));
    (void)reset.step(nav(k));
  }
  const float weights = switched.steering().network().weight_norm();
  CHECK(weights > 0.0f);
  const auto path = north_line();
  CHECK(switched.switch_path(path) == AutopilotError::kOk);
  CHECK(reset.set_path(path) == AutopilotError::kOk);
  DOUBLES_EQUAL(weights, switched.steering().network().weight_norm(), 0.0);
  DOUBLES_EQUAL(0.0, reset.steering().network().weight_norm(), 0.0);
  double switched_diff = 0.0, reset_diff = 0.0;
  for (; k < 350; ++k) {
    const AutopilotOutput a = alone.step(nav(k));
    const AutopilotOutput b = switched.step(nav(k));
    const AutopilotOutput c = reset.step(nav(k));
    switched_diff =
        std::fmax(switched_diff, std::fabs(b.command.rudder_rad - a.command.rudder_rad) +
                                     std::fabs(b.command.stern_rad - a.command.stern_rad));
    reset_diff = std::fmax(reset_diff, std::fabs(c.command.rudder_rad - a.command.rudder_rad) +
                                           std::fabs(c.command.stern_rad - a.command.stern_rad));
  }
  std::printf("\n  fins after the switch differ by %.2e rad at most; after set_path by %.2e rad",
              switched_diff, reset_diff);
  CHECK(switched_diff < 1e-4);
  CHECK(reset_diff > 1e-2);
  // Refused paths leave the old one in place.
  CHECK(switched.switch_path({}) == AutopilotError::kBadPath);
  LONGS_EQUAL(1, switched.guidance().path().size());
  CHECK(switched.ready());
}

TEST(Autopilot, InvalidNavigationHoldsThePreviousCommand) {
  Autopilot ap = ready(ControllerKind::kAdaptive);
  AutopilotOutput good{};
  for (int k = 0; k < 20; ++k)
    good = ap.step(on_path(R(1.8 * 0.1 * k), R(3), R(12), R(0.2)));
  NavSample stale = on_path(R(4), R(3), R(12), R(0.2));
  stale.valid = false;
  AutopilotOutput held = ap.step(stale);
  CHECK(held.status == AutopilotStatus::kInvalidInput);
  DOUBLES_EQUAL(good.command.rudder_rad, held.command.rudder_rad, 0.0);
  DOUBLES_EQUAL(good.command.rpm_port, held.command.rpm_port, 0.0);
  NavSample nan = on_path(R(4), R(3), R(12), R(0.2));
  nan.depth_m = std::nanf("");
  held = ap.step(nan);
  CHECK(held.status == AutopilotStatus::kInvalidInput);
  DOUBLES_EQUAL(good.command.stern_rad, held.command.stern_rad, 0.0);
}

TEST(Autopilot, OffsetToStarboardSteersToPortAndDeepRises) {
  // 5 m east of a northbound line (e_y = +5), 3 m too deep, heading north: LOS asks for a
  // course to port (chi_d < 0), so the rudder goes positive (positive rudder turns to port);
  // too deep, so the stern plane goes negative (nose up).
  for (const ControllerKind kind : {ControllerKind::kAdaptive, ControllerKind::kBaseline}) {
    Autopilot ap = ready(kind);
    AutopilotOutput out{};
    for (int k = 0; k < 30; ++k)
      out = ap.step(on_path(R(0.18 * k), R(5), R(13), R(0)));
    DOUBLES_EQUAL(5.0, out.telemetry.cross_track_m, 0.01);
    DOUBLES_EQUAL(3.0, out.telemetry.vertical_track_m, 0.01);
    CHECK(out.telemetry.course_desired_rad < R(-0.3));
    CHECK(out.command.rudder_rad > R(0.01));
    CHECK(out.command.stern_rad < R(-0.01));
    // At u = u_d both speed laws start from zero thrust (no drag feedforward: the ANN
    // learns it, the PI integrates it), so only the split is checked here.
    DOUBLES_EQUAL(out.command.rpm_port, out.command.rpm_stbd, 0.0);
  }
}

TEST(Autopilot, SlowerThanWantedAddsThrust) {
  Autopilot ap = ready(ControllerKind::kAdaptive);
  NavSample slow = on_path(R(0), R(0), R(10), R(0));
  slow.surge_mps = R(1.0);
  NavSample fast = slow;
  fast.surge_mps = R(2.5);
  Autopilot ap2 = ready(ControllerKind::kAdaptive);
  const AutopilotOutput a = ap.step(slow);
  const AutopilotOutput b = ap2.step(fast);
  CHECK(a.telemetry.thrust_n > b.telemetry.thrust_n);
  DOUBLES_EQUAL(-0.8, a.telemetry.speed_error_mps, 1e-6);
}

TEST(Autopilot, CompletionIsReportedAtTheEndOfThePath) {
  Autopilot ap = ready(ControllerKind::kAdaptive);
  AutopilotOutput out = ap.step(on_path(R(100), R(0), R(10), R(0)));
  CHECK_FALSE(out.telemetry.complete);
  out = ap.step(on_path(R(501), R(0), R(10), R(0)));
  CHECK_TRUE(out.telemetry.complete);
  CHECK(out.status == AutopilotStatus::kComplete);
}
