// Crab angle from the velocity over ground: value, filter, low-speed guard, bounds.
#include <CppUTest/TestHarness.h>

#include <cmath>

#include "firmware/core/guidance/crab_compensation.hpp"

using auv::core::R;
using namespace auv::core::guidance;

namespace {

constexpr double kPi = 3.14159265358979323846;

CrabEstimator estimator(double tau_s, double min_speed = 0.3, double max_crab = 0.5) {
  CrabConfig config;
  config.filter_time_constant_s = R(tau_s);
  config.min_ground_speed_mps = R(min_speed);
  config.max_crab_rad = R(max_crab);
  CrabEstimator crab;
  CHECK(crab.configure(config) == CrabConfigError::kOk);
  return crab;
}

}  // namespace

TEST_GROUP(Crab){};

TEST(Crab, CrossCurrentFromTheWestGivesAPositiveCrabAngle) {
  // Heading north at 1.8 m/s through the water, current 0.25 m/s towards east.
  CrabEstimator crab = estimator(0);
  const CrabOutput out = crab.update(R(1.8), R(0.25), R(0), R(0.1));
  CHECK(out.valid);
  DOUBLES_EQUAL(std::atan2(0.25, 1.8), out.course_rad, 1e-6);
  DOUBLES_EQUAL(std::atan2(0.25, 1.8), out.crab_rad, 1e-6);  // course right of heading
  DOUBLES_EQUAL(std::hypot(1.8, 0.25), out.ground_speed_mps, 1e-6);
}

TEST(Crab, CrabIsTheWrappedDifferenceOfCourseAndHeading) {
  CrabEstimator crab = estimator(0);
  // Heading 3.0 rad, course -3.0 rad: 0.283 rad to starboard across +-pi, not -6.
  const CrabOutput out = crab.update(R(std::cos(-3.0)), R(std::sin(-3.0)), R(3.0), R(0.1));
  DOUBLES_EQUAL(-6.0 + 2 * kPi, out.crab_rad, 1e-5);
}

TEST(Crab, FirstOrderFilterApproachesTheMeasurement) {
  CrabEstimator crab = estimator(2.0);
  const double beta = std::atan2(0.25, 1.8);
  const CrabOutput first = crab.update(R(1.8), R(0.25), R(0), R(0.1));
  DOUBLES_EQUAL(beta, first.crab_measured_rad, 1e-6);
  DOUBLES_EQUAL((1 - std::exp(-0.1 / 2.0)) * beta, first.crab_rad, 1e-6);
  CrabOutput out = first;
  for (int k = 1; k < 20; ++k) {  // 2 s = one time constant in all
    out = crab.update(R(1.8), R(0.25), R(0), R(0.1));
  }
  DOUBLES_EQUAL((1 - std::exp(-1.0)) * beta, out.crab_rad, 1e-5);
}

TEST(Crab, RateIsTheChangeOfTheEstimatePerSecondAfterTheFirstValidStep) {
  CrabEstimator crab = estimator(2.0);
  const double beta = std::atan2(0.25, 1.8);
  const double g = 1 - std::exp(-0.1 / 2.0);
  const CrabOutput first = crab.update(R(1.8), R(0.25), R(0), R(0.1));
  DOUBLES_EQUAL(0.0, first.crab_rate_rps, 0.0);  // a jump from the guard's zero
  const CrabOutput second = crab.update(R(1.8), R(0.25), R(0), R(0.1));
  DOUBLES_EQUAL(g * (beta - g * beta) / 0.1, second.crab_rate_rps, 1e-5);
  (void)crab.update(R(0), R(0), R(0), R(0.1));  // stopped: rate back to zero
  DOUBLES_EQUAL(0.0, crab.update(R(1.8), R(0.25), R(0), R(0.1)).crab_rate_rps, 0.0);
}

TEST(Crab, BelowTheSpeedThresholdTheCrabIsZero) {
  CrabEstimator crab = estimator(0, 0.3);
  CHECK(crab.update(R(1.8), R(0.25), R(0), R(0.1)).crab_rad > R(0.1));
  const CrabOutput slow = crab.update(R(0.1), R(0.2), R(0), R(0.1));  // 0.22 m/s
  CHECK_FALSE(slow.valid);
  DOUBLES_EQUAL(0.0, slow.crab_rad, 0.0);
  DOUBLES_EQUAL(0.0, crab.crab_rad(), 0.0);
  CHECK_FALSE(crab.update(R(0), R(0), R(0), R(0.1)).valid);  // at rest
}

TEST(Crab, CrabIsBounded) {
  CrabEstimator crab = estimator(0, 0.1, 0.5);
  DOUBLES_EQUAL(0.5, crab.update(R(0.3), R(1.0), R(0), R(0.1)).crab_rad, 1e-6);
  DOUBLES_EQUAL(-0.5, crab.update(R(0.3), R(-1.0), R(0), R(0.1)).crab_rad, 1e-6);
}

TEST(Crab, DisabledGivesZero) {
  CrabConfig config;
  config.enabled = false;
  CrabEstimator crab;
  CHECK(crab.configure(config) == CrabConfigError::kOk);
  DOUBLES_EQUAL(0.0, crab.update(R(1.8), R(0.25), R(0), R(0.1)).crab_rad, 0.0);
}

TEST(Crab, BadConfigurationIsRefused) {
  CrabConfig config;
  config.filter_time_constant_s = R(-1);
  CHECK(validate(config) == CrabConfigError::kBadTimeConstant);
  config = CrabConfig{};
  config.min_ground_speed_mps = R(-0.1);
  CHECK(validate(config) == CrabConfigError::kBadMinSpeed);
  config = CrabConfig{};
  config.max_crab_rad = R(0);
  CHECK(validate(config) == CrabConfigError::kBadMaxCrab);
  config.max_crab_rad = R(2);
  CHECK(validate(config) == CrabConfigError::kBadMaxCrab);
}
