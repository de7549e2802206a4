// LOS (eq. 44) and integral LOS: values, sign and bounds of the integral, configuration.
#include <CppUTest/TestHarness.h>

#include <cmath>

#include "firmware/core/guidance/los.hpp"

using auv::core::R;
using namespace auv::core::guidance;

namespace {

constexpr double kPi = 3.14159265358979323846;

LosConfig plain(double length_m, double n) {
  LosConfig config;
  config.vehicle_length_m = R(length_m);
  config.lookahead_factor = R(n);
  config.integral_enabled = false;
  return config;
}

LosConfig integral(double sigma, double limit_rad) {
  LosConfig config = plain(5, 2);  // Delta = 10 m
  config.integral_enabled = true;
  config.integral_gain = R(sigma);
  config.integral_limit_rad = R(limit_rad);
  return config;
}

}  // namespace

TEST_GROUP(Los){};

TEST(Los, LookaheadIsNTimesTheVehicleLength) {
  LosGuidance los;
  CHECK(los.configure(plain(5.3, 3)) == LosConfigError::kOk);
  DOUBLES_EQUAL(15.9, los.lookahead_m(), 1e-5);
}

TEST(Los, OnThePathTheCourseIsThePathCourse) {
  LosGuidance los;
  CHECK(los.configure(plain(5, 2)) == LosConfigError::kOk);
  DOUBLES_EQUAL(0.3, los.update(R(0.3), R(0), R(0.1)).course_desired_rad, 1e-6);
}

TEST(Los, OneLookaheadToStarboardSteersFortyFiveDegreesToPort) {
  LosGuidance los;
  CHECK(los.configure(plain(5, 2)) == LosConfigError::kOk);
  const LosOutput right = los.update(R(0.3), R(10), R(0.1));
  DOUBLES_EQUAL(0.3 - kPi / 4, right.course_desired_rad, 1e-6);  // atan(-1) = -45 deg
  DOUBLES_EQUAL(-kPi / 4, right.course_offset_rad, 1e-6);
  const LosOutput left = los.update(R(0.3), R(-10), R(0.1));
  DOUBLES_EQUAL(0.3 + kPi / 4, left.course_desired_rad, 1e-6);  // atan(+1) = +45 deg
}

TEST(Los, DesiredCourseIsWrapped) {
  LosGuidance los;
  CHECK(los.configure(plain(5, 2)) == LosConfigError::kOk);
  DOUBLES_EQUAL(3.0 + kPi / 4 - 2 * kPi, los.update(R(3), R(-10), R(0.1)).course_desired_rad, 1e-5);
}

TEST(Los, PlainLosKeepsNoIntegral) {
  LosGuidance los;
  CHECK(los.configure(plain(5, 2)) == LosConfigError::kOk);
  for (int k = 0; k < 100; ++k) {
    (void)los.update(R(0), R(3), R(0.1));
  }
  DOUBLES_EQUAL(0.0, los.integral_m(), 0.0);
}

TEST(Los, IntegralGrowsWithTheSignOfTheCrossTrackAndSteersFurther) {
  LosGuidance los;
  CHECK(los.configure(integral(0.2, 0.5)) == LosConfigError::kOk);
  // First step: chi_d from y_int = 0, then y_int = dt Delta e / (Delta^2 + e^2).
  const LosOutput first = los.update(R(0), R(2), R(0.1));
  DOUBLES_EQUAL(std::atan(-2.0 / 10.0), first.course_desired_rad, 1e-6);
  DOUBLES_EQUAL(0.1 * 10 * 2 / (100.0 + 4.0), first.integral_m, 1e-6);
  LosOutput out = first;
  for (int k = 0; k < 50; ++k) {
    out = los.update(R(0), R(2), R(0.1));
  }
  CHECK(out.integral_m > first.integral_m);
  CHECK(out.course_desired_rad < std::atan(-2.0 / 10.0));  // more to port than plain LOS
  const double y_int = los.integral_m();  // chi_d uses the state before this update
  DOUBLES_EQUAL(std::atan(-(2.0 + 0.2 * y_int) / 10.0),
                los.update(R(0), R(2), R(0.1)).course_desired_rad, 1e-6);

  los.reset_integral();
  for (int k = 0; k < 50; ++k) {
    out = los.update(R(0), R(-2), R(0.1));
  }
  CHECK(out.integral_m < 0);
  CHECK(out.course_desired_rad > std::atan(2.0 / 10.0));
}

TEST(Los, IntegralStaysWithinItsCourseBiasBound) {
  LosGuidance los;
  CHECK(los.configure(integral(0.2, 0.5)) == LosConfigError::kOk);
  const double bound = 10.0 * std::tan(0.5) / 0.2;
  DOUBLES_EQUAL(bound, los.integral_bound_m(), 1e-3);
  double largest = 0.0;
  for (int k = 0; k < 20000; ++k) {
    const LosOutput out = los.update(R(0), R(40), R(0.1));
    largest = std::fmax(largest, std::fabs(out.integral_m));
  }
  CHECK(largest <= bound + 1e-3);
  DOUBLES_EQUAL(bound, los.integral_m(), 1e-3);  // it does reach it under a steady error
  for (int k = 0; k < 20000; ++k) {
    (void)los.update(R(0), R(-40), R(0.1));
  }
  DOUBLES_EQUAL(-bound, los.integral_m(), 1e-3);
}

TEST(Los, IntegralRateFallsOffWithTheCorrectedError) {
  // dy/dt = Delta e / (Delta^2 + (e + sigma y)^2): at e = Delta the rate is 1/2.
  LosGuidance los;
  CHECK(los.configure(integral(0.2, 1.2)) == LosConfigError::kOk);
  DOUBLES_EQUAL(0.5 * 0.01, los.update(R(0), R(10), R(0.01)).integral_m, 1e-6);
}

TEST(Los, ConfigurationOutsideThePaperRangeIsRefused) {
  LosGuidance los;
  CHECK(los.configure(plain(5, 1.9)) == LosConfigError::kBadLookaheadFactor);
  CHECK(los.configure(plain(5, 5.1)) == LosConfigError::kBadLookaheadFactor);
  CHECK(los.configure(plain(0, 3)) == LosConfigError::kBadVehicleLength);
  CHECK(los.configure(integral(0, 0.5)) == LosConfigError::kBadIntegralGain);
  CHECK(los.configure(integral(0.2, 0)) == LosConfigError::kBadIntegralLimit);
  CHECK(los.configure(integral(0.2, 1.6)) == LosConfigError::kBadIntegralLimit);
  CHECK(los.configure(plain(5, 5)) == LosConfigError::kOk);
  DOUBLES_EQUAL(25.0, los.lookahead_m(), 1e-5);
  // A refused configuration leaves the previous one in place.
  CHECK(los.configure(plain(5, 9)) == LosConfigError::kBadLookaheadFactor);
  DOUBLES_EQUAL(25.0, los.lookahead_m(), 1e-5);
}
