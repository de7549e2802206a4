// Guidance as a whole: LOS on lines and arcs, course to heading, depth and its rate,
// crab compensation and ILOS against a cross current, status and error values.
#include <CppUTest/TestHarness.h>

#include <array>
#include <cmath>

#include "firmware/core/guidance/guidance.hpp"
#include "firmware/core/guidance/paper_mission.hpp"

using auv::core::R;
using namespace auv::core::guidance;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
constexpr double kDt = 0.1;
constexpr double kDelta = 2 * 5.3;  // default n L

NedPoint ned(double n, double e, double d = 0.0) {
  return NedPoint{R(n), R(e), R(d)};
}

GuidanceInputs at(double n, double e, double d, double heading_rad = 0.0, double vn = 0.0,
                  double ve = 0.0) {
  GuidanceInputs in;
  in.position = ned(n, e, d);
  in.heading_rad = R(heading_rad);
  in.ground_north_mps = R(vn);
  in.ground_east_mps = R(ve);
  return in;
}

Guidance with_path(std::span<const PathSegment> segments, const GuidanceConfig& config = {}) {
  Guidance guidance;
  CHECK(guidance.configure(config) == GuidanceError::kOk);
  CHECK(guidance.set_path(segments) == GuidanceError::kOk);
  return guidance;
}

std::array<PathSegment, 1> northbound_line() {
  const SegmentResult line = make_line(ned(0, 0, 5), ned(5000, 0, 5));
  CHECK(line.error == PathError::kOk);
  return {line.segment};
}

std::array<PathSegment, 1> paper_spiral() {
  const SegmentResult helix = make_paper_spiral();
  CHECK(helix.error == PathError::kOk);
  return {helix.segment};
}

/// Point on a circle of radius `rho` about the origin at `bearing_deg`.
NedPoint polar(double rho, double bearing_deg, double down) {
  return ned(rho * std::cos(bearing_deg * kDeg), rho * std::sin(bearing_deg * kDeg), down);
}

}  // namespace

TEST_GROUP(Guidance){};

TEST(Guidance, LosOnALineForZeroAndPlusMinusOneLookahead) {
  const auto path = northbound_line();
  Guidance guidance = with_path(path);
  DOUBLES_EQUAL(0.0, guidance.update(at(50, 0, 5), R(kDt)).course_desired_rad, 1e-6);
  const GuidanceOutput right = guidance.update(at(50, kDelta, 5), R(kDt));
  DOUBLES_EQUAL(kDelta, right.cross_track_m, 1e-4);
  DOUBLES_EQUAL(-kPi / 4, right.course_desired_rad, 1e-5);
  DOUBLES_EQUAL(+kPi / 4, guidance.update(at(50, -kDelta, 5), R(kDt)).course_desired_rad, 1e-5);
}

TEST(Guidance, LosOnAnArcForZeroAndPlusMinusOneLookahead) {
  // Paper spiral at its east point: tangent south (pi); e_y = R - rho.
  const auto path = paper_spiral();
  Guidance guidance = with_path(path);
  const GuidanceOutput on = guidance.update(at(0, 30, 0.5, kPi / 2), R(kDt));
  DOUBLES_EQUAL(kPi, on.path_course_rad, 1e-5);
  DOUBLES_EQUAL(kPi, on.course_desired_rad, 1e-5);
  const GuidanceOutput inside = guidance.update(at(0, 30 - kDelta, 0.5, kPi / 2), R(kDt));
  DOUBLES_EQUAL(kDelta, inside.cross_track_m, 1e-4);
  DOUBLES_EQUAL(kPi - kPi / 4, inside.course_desired_rad, 1e-5);  // towards the centre
  const GuidanceOutput outside = guidance.update(at(0, 30 + kDelta, 0.5, kPi / 2), R(kDt));
  DOUBLES_EQUAL(kPi + kPi / 4 - 2 * kPi, outside.course_desired_rad, 1e-5);  // wrapped
}

TEST(Guidance, PaperStartTurnsRightTowardsTheCircleFromTheMeasuredHeading) {
  const auto path = paper_spiral();
  Guidance guidance = with_path(path);
  const StartPose pose = paper_start_pose();
  GuidanceInputs in;
  in.position = pose.position;
  in.heading_rad = pose.heading_rad;  // at rest: no crab estimate
  const GuidanceOutput out = guidance.update(in, R(kDt));
  CHECK(out.status == GuidanceStatus::kOk);
  const double chi_d = std::remainder(kPi + std::atan(5.0 / kDelta), 2 * kPi);
  DOUBLES_EQUAL(-5.0, out.cross_track_m, 1e-4);
  DOUBLES_EQUAL(chi_d, out.course_desired_rad, 1e-5);
  DOUBLES_EQUAL(chi_d, out.heading_desired_rad, 1e-5);
  DOUBLES_EQUAL(0.0, out.crab_rad, 0.0);
  DOUBLES_EQUAL(0.5, out.depth_desired_m, 1e-6);
  DOUBLES_EQUAL(0.0, out.vertical_track_m, 1e-6);
  DOUBLES_EQUAL(0.0, out.progress_m, 1e-4);
  // The reference starts at the measured 90 deg, at rest, accelerating (omega^2 e with
  // omega = 0.5) towards chi_d the short way, which is to the right: e = chi_d - 90 + 360.
  const double e = chi_d - kPi / 2 + 2 * kPi;
  CHECK(e > 0 && e < kPi);
  DOUBLES_EQUAL(kPi / 2, out.heading_ref_rad, 1e-6);
  DOUBLES_EQUAL(0.0, out.heading_rate_ref_rps, 0.0);
  DOUBLES_EQUAL(0.25 * e, out.heading_accel_ref_rps2, 1e-5);
  const GuidanceOutput next = guidance.update(in, R(kDt));
  DOUBLES_EQUAL(0.25 * e * kDt, next.heading_rate_ref_rps, 1e-5);
  DOUBLES_EQUAL(kPi / 2 + 0.25 * e * kDt * kDt, next.heading_ref_rad, 1e-5);
}

TEST(Guidance, DepthRateFromTheHelixSlopeAndTheProgressRate) {
  const auto path = paper_spiral();
  Guidance guidance = with_path(path);
  const double slope = 10.0 / (2 * kPi * 30.0);
  // On the circle at the south point (a quarter turn), moving west (the tangent) at 1.8.
  const GuidanceOutput on = guidance.update(at(-30, 0, 3.0, -kPi / 2, 0.0, -1.8), R(kDt));
  DOUBLES_EQUAL(1.8, on.progress_rate_mps, 1e-5);
  DOUBLES_EQUAL(slope * 1.8, on.depth_rate_desired_mps, 1e-6);
  DOUBLES_EQUAL(0.5 + 2.5, on.depth_desired_m, 1e-4);
  DOUBLES_EQUAL(1.8 / 30.0, on.path_turn_rate_rps, 1e-6);  // the tangent turns right
  // 5 m outside, same ground velocity: the closest point moves R / rho as fast.
  const GuidanceOutput off = guidance.update(at(-35, 0, 3.0, -kPi / 2, 0.0, -1.8), R(kDt));
  DOUBLES_EQUAL(1.8 * 30.0 / 35.0, off.progress_rate_mps, 1e-5);
  DOUBLES_EQUAL(slope * 1.8 * 30.0 / 35.0, off.depth_rate_desired_mps, 1e-6);
  // Only the along-track component counts: moving radially gives no progress.
  const GuidanceOutput radial = guidance.update(at(-35, 0, 3.0, kPi, -1.8, 0.0), R(kDt));
  DOUBLES_EQUAL(0.0, radial.progress_rate_mps, 1e-5);
}

TEST(Guidance, ReferenceFeedforwardIsPathTurnRateMinusCrabRate) {
  const auto path = paper_spiral();
  GuidanceConfig config;
  config.crab.filter_time_constant_s = R(0);
  Guidance guidance = with_path(path, config);
  // South point of the circle, heading west, ground velocity west 1.8 then with a
  // 0.25 m/s current towards north: beta goes from 0 to atan2(.., ..) - (-pi/2).
  (void)guidance.update(at(-30, 0, 3.0, -kPi / 2, 0.0, -1.8), R(kDt));
  const GuidanceOutput out = guidance.update(at(-30, 0, 3.0, -kPi / 2, 0.25, -1.8), R(kDt));
  const double beta = std::atan2(-1.8, 0.25) + kPi / 2;
  DOUBLES_EQUAL(beta, out.crab_rad, 1e-5);
  DOUBLES_EQUAL(beta / kDt, out.crab_rate_rps, 1e-4);
  DOUBLES_EQUAL(1.8 / 30.0, out.path_turn_rate_rps, 1e-5);  // along-track speed 1.8
  DOUBLES_EQUAL(1.8 / 30.0 - beta / kDt, out.heading_rate_ff_rps, 1e-4);

  config.path_rate_feedforward = false;
  Guidance plain = with_path(path, config);
  DOUBLES_EQUAL(0.0, plain.update(at(-30, 0, 3.0, -kPi / 2, 0.0, -1.8), R(kDt)).heading_rate_ff_rps,
                0.0);
}

namespace {

/// RMS over t >= 100 s of psi_d - psi_ref for a vehicle flying the paper spiral `rho_m` from
/// its axis, on its tangent, at a ground speed that swings as a current's would (1.8 +- 0.25
/// m/s once per turn), heading along the track (no crab).
double heading_reference_lag_rms(const GuidanceConfig& config, double rho_m) {
  const auto path = paper_spiral();
  Guidance guidance = with_path(path, config);
  double bearing = 90.0 * kDeg;  // the helix starts east of its axis, 0.5 m deep
  double sum2 = 0.0;
  int n = 0;
  for (int k = 0; k <= 3000; ++k) {
    const double t = k * kDt;
    const double speed = 1.8 + 0.25 * std::sin(0.06 * t);
    const double course = bearing + kPi / 2;  // clockwise seen from above
    const double depth = 0.5 + 10.0 * (bearing - 90.0 * kDeg) / (2 * kPi);
    GuidanceInputs in =
        at(rho_m * std::cos(bearing), rho_m * std::sin(bearing), depth,
           std::remainder(course, 2 * kPi), speed * std::cos(course), speed * std::sin(course));
    in.surge_mps = R(speed);
    const GuidanceOutput out = guidance.update(in, R(kDt));
    if (t >= 100.0) {
      const double lag =
          std::remainder(double(out.heading_desired_rad - out.heading_ref_rad), 2 * kPi);
      sum2 += lag * lag;
      ++n;
    }
    bearing += speed * kDt / rho_m;  // along its own circle
  }
  return std::sqrt(sum2 / n);
}

}  // namespace

TEST(Guidance, TheTurnAccelerationFedForwardHalvesTheReferencesLagOnTheHelix) {
  // The turn rate kappa ds/dt swings with the ground speed; fed its rate alone, the reference
  // lags psi_d by (d/dt kappa ds/dt) / omega^2, 0.002 rad here. Fed through the 10 s low-pass
  // too, about half of that is left (|j w tau / (1 + j w tau)| = 0.51 at 0.06 rad/s).
  GuidanceConfig rate_only;
  GuidanceConfig with_accel;
  with_accel.turn_accel_smoothing_s = R(10);
  const double lag_rate_only = heading_reference_lag_rms(rate_only, 30.0);
  const double lag_with_accel = heading_reference_lag_rms(with_accel, 30.0);
  CHECK(lag_rate_only > 0.001);
  CHECK(lag_with_accel < 0.6 * lag_rate_only);
  // 2 m off the path (beyond 0.05 Delta) the closest point's rate is not fed: the same reference.
  DOUBLES_EQUAL(heading_reference_lag_rms(rate_only, 32.0),
                heading_reference_lag_rms(with_accel, 32.0), 0.0);
  with_accel.turn_accel_smoothing_s = R(-1);
  CHECK(validate(with_accel) == GuidanceError::kBadTurnAccel);
}

TEST(Guidance, HeadingIsCourseMinusTheMeasuredCrab) {
  GuidanceConfig config;
  config.crab.filter_time_constant_s = R(0);
  const auto path = northbound_line();
  Guidance guidance = with_path(path, config);
  // On the line heading north, 1.8 m/s through the water, current 0.25 m/s east.
  const GuidanceOutput out = guidance.update(at(50, 0, 5, 0.0, 1.8, 0.25), R(kDt));
  const double beta = std::atan2(0.25, 1.8);
  DOUBLES_EQUAL(beta, out.crab_rad, 1e-6);
  DOUBLES_EQUAL(0.0, out.course_desired_rad, 1e-6);
  DOUBLES_EQUAL(-beta, out.heading_desired_rad, 1e-6);  // point into the current
}

namespace {

struct CurrentRun {
  double cross_track_m = 0.0;
  double integral_m = 0.0;
};

/// Point-mass vehicle that holds psi = psi_d exactly: 1.8 m/s through the water along its
/// heading, plus a 0.25 m/s current towards east, on the northbound line.
CurrentRun fly_northbound_in_a_cross_current(const GuidanceConfig& config, int steps) {
  const auto path = northbound_line();
  Guidance guidance = with_path(path, config);
  double n = 0.0, e = 0.0, psi = 0.0;
  GuidanceOutput out;
  for (int k = 0; k < steps; ++k) {
    const double vn = 1.8 * std::cos(psi);
    const double ve = 1.8 * std::sin(psi) + 0.25;
    n += vn * kDt;
    e += ve * kDt;
    out = guidance.update(at(n, e, 5, psi, vn, ve), R(kDt));
    psi = out.heading_desired_rad;
  }
  return CurrentRun{out.cross_track_m, out.ilos_integral_m};
}

// Steady state with the vehicle crabbing: chi = 0 needs 1.8 sin(psi) = -0.25.
const double kSteadyHeading = -std::asin(0.25 / 1.8);

}  // namespace

TEST(Guidance, WithoutCrabCompensationLosLeavesASteadyCrossTrackError) {
  GuidanceConfig config;
  config.crab.enabled = false;
  const CurrentRun run = fly_northbound_in_a_cross_current(config, 3000);
  // psi = chi_d = atan(-e_y / Delta) = kSteadyHeading.
  DOUBLES_EQUAL(kDelta * std::tan(-kSteadyHeading), run.cross_track_m, 0.02);
}

TEST(Guidance, CrabCompensationRemovesTheCrossTrackErrorInACurrent) {
  GuidanceConfig config;
  config.crab.filter_time_constant_s = R(1);
  const CurrentRun run = fly_northbound_in_a_cross_current(config, 3000);
  DOUBLES_EQUAL(0.0, run.cross_track_m, 0.02);
}

TEST(Guidance, IntegralLosRemovesTheCrossTrackErrorInACurrent) {
  GuidanceConfig config;
  config.crab.enabled = false;
  config.los.integral_enabled = true;
  config.los.integral_gain = R(0.2);
  const CurrentRun run = fly_northbound_in_a_cross_current(config, 5000);
  DOUBLES_EQUAL(0.0, run.cross_track_m, 0.02);
  // sigma y_int takes the place of e_y: sigma y_int = Delta tan(-psi).
  DOUBLES_EQUAL(kDelta * std::tan(-kSteadyHeading) / 0.2, run.integral_m, 0.1);
}

TEST(Guidance, IntegralIsResetWhenTheSegmentSwitches) {
  GuidanceConfig config;
  config.los.integral_enabled = true;
  Path<2> path;
  CHECK(path.add(make_line(ned(0, 0), ned(100, 0))) == PathError::kOk);
  CHECK(path.add(make_line(ned(100, 0), ned(100, 100))) == PathError::kOk);
  Guidance guidance;
  CHECK(guidance.configure(config) == GuidanceError::kOk);
  CHECK(guidance.set_path(path) == GuidanceError::kOk);
  for (int k = 0; k < 100; ++k) {
    (void)guidance.update(at(50, 3, 0), R(kDt));
  }
  CHECK(guidance.los().integral_m() > R(1));
  // Past the first leg: on the eastbound one, 2 m to port (north). Reset, then one step
  // of dy/dt = Delta e / (Delta^2 + e^2) from zero.
  const GuidanceOutput out = guidance.update(at(102, 5, 0), R(kDt));
  CHECK(out.segment_switched);
  LONGS_EQUAL(1, out.segment_index);
  DOUBLES_EQUAL(-2.0, out.cross_track_m, 1e-4);
  DOUBLES_EQUAL(kDt * kDelta * -2.0 / (kDelta * kDelta + 4.0), out.ilos_integral_m, 1e-5);
}

TEST(Guidance, CompletesThePaperSpiralAfterThreeTurns) {
  const auto path = paper_spiral();
  Guidance guidance = with_path(path);
  GuidanceOutput out;
  for (int k = 0; k <= 1079; ++k) {
    out = guidance.update(GuidanceInputs{polar(30, 90 + k, 0.5 + 10 * k / 360.0)}, R(kDt));
    CHECK_FALSE(out.complete);
  }
  DOUBLES_EQUAL(0.5 + 10 * 1079 / 360.0, out.depth_desired_m, 1e-3);
  DOUBLES_EQUAL(30 * 1079 * kDeg, out.progress_m, 2e-2);
  out = guidance.update(GuidanceInputs{polar(30, 90 + 1081, 30.5)}, R(kDt));
  CHECK(out.complete);
  guidance.reset();
  out = guidance.update(GuidanceInputs{polar(30, 90 + 1, 0.5)}, R(kDt));
  CHECK_FALSE(out.complete);
  DOUBLES_EQUAL(30 * kDeg, out.progress_m, 1e-3);
}

TEST(Guidance, InvalidInputRepeatsThePreviousOutput) {
  const auto path = northbound_line();
  Guidance guidance = with_path(path);
  const GuidanceOutput good = guidance.update(at(50, 2, 5), R(kDt));
  const GuidanceOutput zero_dt = guidance.update(at(60, 9, 5), R(0));
  CHECK(zero_dt.status == GuidanceStatus::kInvalidInput);
  DOUBLES_EQUAL(good.cross_track_m, zero_dt.cross_track_m, 0.0);
  const GuidanceOutput nan_pos = guidance.update(at(std::nan(""), 9, 5), R(kDt));
  CHECK(nan_pos.status == GuidanceStatus::kInvalidInput);
  DOUBLES_EQUAL(good.heading_ref_rad, nan_pos.heading_ref_rad, 0.0);
}

TEST(Guidance, WithoutAPathTheStatusSaysSo) {
  Guidance guidance;
  CHECK(guidance.update(at(0, 0, 0), R(kDt)).status == GuidanceStatus::kNoPath);
}

TEST(Guidance, BadConfigurationOrPathIsRefusedAndTheOldOneKept) {
  const auto path = northbound_line();
  Guidance guidance = with_path(path);
  GuidanceConfig bad;
  bad.los.lookahead_factor = R(7);
  CHECK(guidance.configure(bad) == GuidanceError::kBadLosConfig);
  DOUBLES_EQUAL(kDelta, guidance.los().lookahead_m(), 1e-5);
  bad = GuidanceConfig{};
  bad.crab.filter_time_constant_s = R(-1);
  CHECK(guidance.configure(bad) == GuidanceError::kBadCrabConfig);
  bad = GuidanceConfig{};
  bad.heading_reference.natural_frequency_rps = R(0);
  CHECK(guidance.configure(bad) == GuidanceError::kBadReferenceConfig);

  CHECK(guidance.set_path(std::span<const PathSegment>{}) == GuidanceError::kEmptyPath);
  std::array<PathSegment, kMaxPathSegments + 1> too_long{};
  for (auto& segment : too_long) {
    segment = path[0];
  }
  CHECK(guidance.set_path(too_long) == GuidanceError::kPathTooLong);
  PathSegment broken = path[0];
  broken.line.end = broken.line.start;
  CHECK(guidance.set_path(std::span<const PathSegment>(&broken, 1)) ==
        GuidanceError::kBadPathSegment);
  LONGS_EQUAL(1, guidance.path().size());
  DOUBLES_EQUAL(5000.0, segment_length_m(guidance.path()[0]), 1e-2);
}
