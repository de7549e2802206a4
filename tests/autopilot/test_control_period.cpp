// The control period T (AutopilotConfig::period_s) reaches every law, filter and the
// guidance: the presets define the diving command filters in periods (tau = 2 T), and one
// second of control gives the same adaptive state in 10 steps of 0.1 s as in 100 of 0.01 s.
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

/// 0.5 m to starboard, 5 cm too deep (the pitch command stays inside its clamp, which would
/// freeze W1), 0.1 m/s too slow, heading 3 deg off the path: small enough that no
/// weight or b_hat reaches its bound within the second (a projection would hide the period).
NavSample off_the_path() {
  NavSample n;
  n.north_m = R(50);
  n.east_m = R(0.5);
  n.depth_m = R(10.05);
  n.yaw_rad = R(0.05);
  n.pitch_rad = R(0.02);
  n.surge_mps = R(1.7);
  n.ground_north_mps = R(1.7) * std::cos(R(0.05));
  n.ground_east_mps = R(1.7) * std::sin(R(0.05));
  n.valid = true;
  return n;
}

/// The adaptive preset at period_s with every actuator limit out of reach, so that no law
/// saturates (a saturated law freezes its adaptation, which would hide the period).
AutopilotConfig unlimited(GainPreset preset, Real period_s, bool composite) {
  AutopilotConfig c = AutopilotConfig::make(ControllerKind::kAdaptive, preset);
  if (!composite) {
    c.steering.rate_observer_adaptation_weight = R(0);
  }
  c.use_period(period_s);
  control::PropellerMapConfig map = c.propellers;
  map.rpm_max = R(1e6);
  c.use_propellers(map);
  c.limits.fin_limit_rad = R(1e6);
  c.limits.fin_rate_limit_rps = R(1e6);
  c.limits.rpm_rate_limit_per_s = R(1e9);
  c.diving.stern_limit_rad = R(1e6);
  c.steering.rudder_limit_rad = R(1e6);
  return c;
}

struct AfterOneSecond {
  double heading_ref_change_rad, speed_w, dive_w1, steer_w, b_hat_change;
};

AfterOneSecond fly_one_second(GainPreset preset, Real period_s, int steps, bool composite = true) {
  Autopilot ap;
  CHECK(ap.configure(unlimited(preset, period_s, composite)) == AutopilotError::kOk);
  const auto path = north_line();
  CHECK(ap.set_path(path) == AutopilotError::kOk);
  NavSample nav = off_the_path();
  double heading_ref_rad = 0.0;
  for (int k = 0; k < steps; ++k) {
    nav.time_s = period_s * static_cast<Real>(k);
    const AutopilotOutput out = ap.step(nav);
    CHECK_FALSE(out.telemetry.rudder_saturated || out.telemetry.stern_saturated ||
                out.telemetry.thrust_saturated);
    // Step k outputs the reference as it was after k periods: compare both at 0.9 s.
    if (10 * k == 9 * steps) {
      heading_ref_rad = out.telemetry.heading_ref_rad;
    }
  }
  // Changes from the start: the reference starts on the vehicle's heading, b_hat on b_psi.
  const AutopilotConfig& c = ap.config();
  return {heading_ref_rad - off_the_path().yaw_rad, ap.speed().state().weight_norm,
          ap.diving().state().w1_norm, ap.steering().state().weight_norm,
          ap.steering().state().b_hat_rps2_per_rad - c.steering.b_initial_rps2_per_rad};
}

/// |a - b| <= rel |b| (+ a floor for values near 0).
void close(double a, double b, double rel, const char* what) {
  if (!(std::fabs(a - b) <= rel * std::fabs(b) + 1e-9)) {
    FAIL(what);
  }
}

}  // namespace

TEST_GROUP(ControlPeriod){};

TEST(ControlPeriod, ThePresetsAreForTenHertzAndUsePeriodMovesTheDivingFilters) {
  for (const GainPreset preset : {GainPreset::kPaper, GainPreset::kTuned}) {
    AutopilotConfig c = AutopilotConfig::make(ControllerKind::kAdaptive, preset);
    DOUBLES_EQUAL(0.1, c.period_s, 1e-7);
    DOUBLES_EQUAL(0.2, c.diving.filter_time_constant_s, 1e-7);
    c.use_period(R(0.01));
    DOUBLES_EQUAL(0.01, c.period_s, 1e-9);
    DOUBLES_EQUAL(0.02, c.diving.filter_time_constant_s, 1e-9);
    Autopilot ap;
    CHECK(ap.configure(c) == AutopilotError::kOk);
    DOUBLES_EQUAL(0.02, ap.diving().config().filter_time_constant_s, 1e-9);
  }
}

TEST(ControlPeriod, OneSecondOfControlIsTheSameAtTenAndAtOneHundredHertz) {
  // The tuned law without its composite adaptation here; with it in the next test.
  for (const GainPreset preset : {GainPreset::kPaper, GainPreset::kTuned}) {
    const AfterOneSecond slow = fly_one_second(preset, R(0.1), 10, false);
    const AfterOneSecond fast = fly_one_second(preset, R(0.01), 100, false);
    std::printf(
        "\n  %s, after 1 s at 0.1 / 0.01 s: psi_ref moved %.5f / %.5f rad, |W_u| %.5f / "
        "%.5f, |W1| %.6f / %.6f, |W_psi| %.5f / %.5f, b_hat moved %.6f / %.6f",
        preset == GainPreset::kPaper ? "paper" : "tuned w = 0", slow.heading_ref_change_rad,
        fast.heading_ref_change_rad, slow.speed_w, fast.speed_w, slow.dive_w1, fast.dive_w1,
        slow.steer_w, fast.steer_w, slow.b_hat_change, fast.b_hat_change);
    // Euler steps at both rates: what differs is O(T) over one second, a few per cent (the
    // reference model, which moves from rest, 11 %). A law that integrated over a fixed
    // 0.1 s instead of T would differ by a factor of 10.
    CHECK(std::fabs(slow.heading_ref_change_rad) > 1e-3);
    CHECK(slow.speed_w > 1e-3);
    CHECK(slow.dive_w1 > 1e-4);
    CHECK(slow.steer_w > 1e-4);
    CHECK(std::fabs(slow.b_hat_change) > 1e-5);
    close(fast.heading_ref_change_rad, slow.heading_ref_change_rad, 0.15, "heading reference");
    close(fast.speed_w, slow.speed_w, 0.05, "speed weights");
    close(fast.dive_w1, slow.dive_w1, 0.05, "diving W1");
    close(fast.steer_w, slow.steer_w, 0.05, "steering weights");
    close(fast.b_hat_change, slow.b_hat_change, 0.1, "steering b_hat");
  }
}

TEST(ControlPeriod, TheCompositeTermIntegratesItsGrowingErrorLikeTheReferenceModel) {
  // The tuned steering law adapts on P s + w L (r - r_hat) (docs/autopilot.md, "Steering").
  // The observer starts on the measurement, so with the navigation held the second term
  // starts at 0 and grows through the second, like the reference model from rest: Euler's
  // left sum of a ramp over 1 s falls short of the integral by T / 1 s (10 steps: 0.45 of
  // 0.5; 100: 0.495), so the 10 Hz weights are the smaller by up to 9 %. b_hat adapts on
  // the rudder times that term, a product of two ramps: t^2 falls short by up to 14.5 %
  // (0.285 of 1/3). Both are held to the reference model's 15 % (the law without the term:
  // 5 % and 10 %, above); a term integrated over a fixed 0.1 s would differ tenfold.
  const AfterOneSecond slow = fly_one_second(GainPreset::kTuned, R(0.1), 10);
  const AfterOneSecond fast = fly_one_second(GainPreset::kTuned, R(0.01), 100);
  const AfterOneSecond without = fly_one_second(GainPreset::kTuned, R(0.1), 10, false);
  std::printf(
      "\n  tuned, after 1 s at 0.1 / 0.01 s: |W_psi| %.5f / %.5f, b_hat moved %.6f / %.6f "
      "(w = 0: %.5f, %.6f)",
      slow.steer_w, fast.steer_w, slow.b_hat_change, fast.b_hat_change, without.steer_w,
      without.b_hat_change);
  // The term acts: the weights grow several times faster with it.
  CHECK(slow.steer_w > 2.0 * without.steer_w);
  // The left sum's shortfall: 10 Hz below 100 Hz, by less than the reference model's 15 %.
  CHECK(slow.steer_w < fast.steer_w);
  close(fast.steer_w, slow.steer_w, 0.15, "steering weights, composite");
  close(fast.b_hat_change, slow.b_hat_change, 0.15, "steering b_hat, composite");
  // The other laws do not see the term.
  close(fast.speed_w, slow.speed_w, 0.05, "speed weights");
  close(fast.dive_w1, slow.dive_w1, 0.05, "diving W1");
}
