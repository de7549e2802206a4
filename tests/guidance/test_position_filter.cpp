// The guidance's position pre-filter: what it takes out of a noisy INS position, that it
// follows a turning vehicle without lag, restarts at a fix, and stays out of ALOS.
#include <CppUTest/TestHarness.h>

#include <cmath>
#include <random>

#include "firmware/core/guidance/guidance.hpp"

using auv::core::R;
using namespace auv::core::guidance;

namespace {

constexpr double kDt = 0.1;
constexpr double kSpeed = 1.8;

NedPoint ned(double n, double e, double d = 0.0) {
  return NedPoint{R(n), R(e), R(d)};
}

GuidanceConfig filtered(double k_rps) {
  GuidanceConfig config;
  config.position_filter_rps = R(k_rps);
  return config;
}

/// A northbound line far longer than any flight here.
Guidance on_a_line(const GuidanceConfig& config) {
  Path<1> path;
  CHECK(path.add(make_line(ned(0, 0, 5), ned(100000, 0, 5))) == PathError::kOk);
  Guidance guidance;
  CHECK(guidance.configure(config) == GuidanceError::kOk);
  CHECK(guidance.set_path(path) == GuidanceError::kOk);
  return guidance;
}

GuidanceInputs at(double n, double e, double vn, double ve) {
  GuidanceInputs in;
  in.position = ned(n, e, 5);
  in.surge_mps = R(kSpeed);
  in.ground_north_mps = R(vn);
  in.ground_east_mps = R(ve);
  return in;
}

/// RMS of the reported cross-track error against the true one, for a vehicle running the
/// line 2 m to the east of it, with white position noise of sigma_m on north and east.
double cross_track_noise_m(const GuidanceConfig& config, double sigma_m) {
  Guidance guidance = on_a_line(config);
  std::mt19937 rng(11);
  std::normal_distribution<double> noise(0.0, sigma_m);
  double sum2 = 0.0;
  int n = 0;
  for (int k = 0; k < 4000; ++k) {
    const double north = kSpeed * kDt * k;
    const GuidanceOutput out =
        guidance.update(at(north + noise(rng), 2.0 + noise(rng), kSpeed, 0.0), R(kDt));
    if (k > 300) {  // the filter has settled (1 / k = 10 s)
      const double error = double(out.cross_track_m) - 2.0;
      sum2 += error * error;
      ++n;
    }
  }
  return std::sqrt(sum2 / n);
}

}  // namespace

TEST_GROUP(PositionFilter){};

TEST(PositionFilter, OffByDefaultAndRefusesABadCrossoverOrResetDistance) {
  DOUBLES_EQUAL(0.0, double(GuidanceConfig{}.position_filter_rps), 0.0);
  GuidanceConfig config = filtered(-0.1);
  CHECK(validate(config) == GuidanceError::kBadPositionFilter);
  config = filtered(0.1);
  config.position_filter_reset_m = R(0);
  CHECK(validate(config) == GuidanceError::kBadPositionFilter);
  CHECK(validate(filtered(0.1)) == GuidanceError::kOk);
}

TEST(PositionFilter, TakesMostOfAMemsInsPositionNoiseOutOfTheCrossTrackError) {
  const double raw = cross_track_noise_m(GuidanceConfig{}, 0.5);
  const double smooth = cross_track_noise_m(filtered(0.1), 0.5);
  std::printf("\n  cross-track noise with 0.5 m of position noise: raw %.3f m, filtered %.3f m",
              raw, smooth);
  DOUBLES_EQUAL(0.5, raw, 0.05);
  // A first-order low-pass at 0.1 rad/s on white noise at 10 Hz: 0.5 sqrt(0.1 * 0.1 / 2)
  // = 0.035 m.
  CHECK(smooth < 0.05);
}

TEST(PositionFilter, FollowsATurningVehicleWithoutLag) {
  // A 30 m circle at 1.8 m/s, positions and velocities exact: the trapezoid on the velocity
  // leaves only a third-order error, far below the millimetre.
  Guidance guidance = on_a_line(filtered(0.1));
  double worst = 0.0;
  const double radius = 30.0, omega = kSpeed / radius;
  for (int k = 0; k < 2000; ++k) {
    const double t = kDt * k;
    const double north = radius * std::sin(omega * t);
    const double east = radius * (1.0 - std::cos(omega * t));
    const GuidanceOutput out = guidance.update(
        at(north, east, kSpeed * std::cos(omega * t), kSpeed * std::sin(omega * t)), R(kDt));
    // On a northbound line through the origin the cross-track error is the east position.
    worst = std::fmax(worst, std::fabs(double(out.cross_track_m) - east));
  }
  CHECK(worst < 0.001);
}

TEST(PositionFilter, RestartsAtAFixInsteadOfCrawlingTowardsIt) {
  Guidance guidance = on_a_line(filtered(0.1));
  for (int k = 0; k < 100; ++k) {
    (void)guidance.update(at(kSpeed * kDt * k, 1.0, kSpeed, 0.0), R(kDt));
  }
  // The INS is reset 6 m to the east (beyond the 5 m reset distance): believed at once.
  const GuidanceOutput jumped = guidance.update(at(kSpeed * kDt * 100, 7.0, kSpeed, 0.0), R(kDt));
  DOUBLES_EQUAL(7.0, double(jumped.cross_track_m), 1e-3);
  // A 4 m jump is within it: filtered (moved by k dt = 1 % of it).
  const GuidanceOutput near = guidance.update(at(kSpeed * kDt * 101, 11.0, kSpeed, 0.0), R(kDt));
  DOUBLES_EQUAL(7.04, double(near.cross_track_m), 1e-3);
}

TEST(PositionFilter, IsNotAppliedWithAdaptiveLos) {
  // ALOS assumes no velocity over ground: the filter would integrate a wrong one.
  GuidanceConfig config = filtered(0.1);
  use_law(config, GuidanceLaw::kAlos);
  Guidance guidance = on_a_line(config);
  (void)guidance.update(at(0.0, 1.0, kSpeed, 0.0), R(kDt));
  const GuidanceOutput out = guidance.update(at(0.18, 3.0, -7.0, 3.0), R(kDt));
  DOUBLES_EQUAL(3.0, double(out.cross_track_m), 1e-4);
}
