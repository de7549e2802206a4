// The depth rate reference's slew bound: where the vehicle's closest point enters a sloped
// path, dz_d/dt steps from 0 to its slope times the speed; bounded, it ramps. The ramp's
// corners are steps of d2z_d/dt2, which the diving law's third step differentiates once
// more; the low-pass after the slew bounds that jerk.
#include <CppUTest/TestHarness.h>

#include <cmath>

#include "firmware/core/guidance/guidance.hpp"

using auv::core::R;
using namespace auv::core::guidance;

namespace {

constexpr double kDt = 0.1;
constexpr double kSpeed = 1.8;
constexpr double kSlope = 0.1;  // 100 m deeper over 1000 m

struct Entry {
  double largest_step_mps = 0;   ///< largest change of dz_d/dt between two ticks
  double largest_jerk_mps3 = 0;  ///< largest change of d2z_d/dt2 between two ticks, / dt
  double final_rate_mps = 0;
};

/// A vehicle running north at 1.8 m/s from 20 m before the start of a sloped line.
Entry enter(double slew_mps2, double smoothing_s = 0.0) {
  GuidanceConfig config;
  config.depth_rate_slew_mps2 = R(slew_mps2);
  config.depth_rate_smoothing_s = R(smoothing_s);
  Guidance guidance;
  CHECK(guidance.configure(config) == GuidanceError::kOk);
  Path<1> path;
  CHECK(path.add(make_line(NedPoint{R(0), R(0), R(5)}, NedPoint{R(1000), R(0), R(105)})) ==
        PathError::kOk);
  CHECK(guidance.set_path(path) == GuidanceError::kOk);
  Entry entry;
  double last = 0.0;
  double last_accel = 0.0;
  for (int k = 0; k < 300; ++k) {
    GuidanceInputs in;
    in.position = NedPoint{R(-20.0 + kSpeed * kDt * k), R(0), R(5)};
    in.surge_mps = R(kSpeed);
    in.ground_north_mps = R(kSpeed);
    const double rate = double(guidance.update(in, R(kDt)).depth_rate_desired_mps);
    if (k > 0) {
      entry.largest_step_mps = std::fmax(entry.largest_step_mps, std::fabs(rate - last));
      const double accel = (rate - last) / kDt;
      entry.largest_jerk_mps3 =
          std::fmax(entry.largest_jerk_mps3, std::fabs(accel - last_accel) / kDt);
      last_accel = accel;
    }
    last = rate;
  }
  entry.final_rate_mps = last;
  return entry;
}

}  // namespace

TEST_GROUP(DepthRateSlew){};

TEST(DepthRateSlew, WithoutABoundTheRateStepsWhereThePathBegins) {
  const Entry e = enter(0.0);
  // Slope times speed, along the line's own length (sqrt(1 + slope^2) per metre of north).
  const double full = kSlope * kSpeed / std::sqrt(1.0 + kSlope * kSlope);
  DOUBLES_EQUAL(full, e.final_rate_mps, 1e-3);
  CHECK(e.largest_step_mps > 0.5 * full);
}

TEST(DepthRateSlew, BoundedItRampsAndThenHoldsTheSameRate) {
  const Entry e = enter(0.05);
  const double full = kSlope * kSpeed / std::sqrt(1.0 + kSlope * kSlope);
  CHECK(e.largest_step_mps <= 0.05 * kDt + 1e-6);
  DOUBLES_EQUAL(full, e.final_rate_mps, 1e-3);
}

TEST(DepthRateSlew, TheSlewAloneStepsTheAccelerationAtTheRampsCorners) {
  const Entry e = enter(0.05);
  CHECK(e.largest_jerk_mps3 >= 0.9 * 0.05 / kDt);  // 0.05 m/s^2 in one tick
}

TEST(DepthRateSlew, TheLowPassAfterTheSlewBoundsTheJerkAndStillReachesTheRate) {
  const Entry e = enter(0.05, 0.5);
  const double full = kSlope * kSpeed / std::sqrt(1.0 + kSlope * kSlope);
  CHECK(e.largest_jerk_mps3 <= 0.05 / 0.5);  // slew / time constant
  CHECK(e.largest_step_mps <= 0.05 * kDt + 1e-6);
  DOUBLES_EQUAL(full, e.final_rate_mps, 1e-3);
}

TEST(DepthRateSlew, ANegativeOrNonFiniteBoundIsRefused) {
  GuidanceConfig config;
  config.depth_rate_slew_mps2 = R(-0.1);
  CHECK(validate(config) == GuidanceError::kBadDepthRateSlew);
  config.depth_rate_slew_mps2 = R(0.05);
  config.depth_rate_smoothing_s = R(-1);
  CHECK(validate(config) == GuidanceError::kBadDepthRateSlew);
  config.depth_rate_smoothing_s = R(NAN);
  CHECK(validate(config) == GuidanceError::kBadDepthRateSlew);
  DOUBLES_EQUAL(0.0, double(GuidanceConfig{}.depth_rate_slew_mps2), 0.0);
  DOUBLES_EQUAL(0.0, double(GuidanceConfig{}.depth_rate_smoothing_s), 0.0);
}
