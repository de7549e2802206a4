// Heading reference model: step response, derivative consistency, wrap-around, limits,
// rate feedforward.
#include <CppUTest/TestHarness.h>

#include <cmath>

#include "firmware/core/guidance/reference_model.hpp"

using auv::core::R;
using namespace auv::core::guidance;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
constexpr double kDt = 0.1;

HeadingReferenceModel model(double omega, double zeta, double max_rate = 0, double max_accel = 0) {
  ReferenceModelConfig config;
  config.natural_frequency_rps = R(omega);
  config.damping_ratio = R(zeta);
  config.max_rate_rps = R(max_rate);
  config.max_accel_rps2 = R(max_accel);
  HeadingReferenceModel m;
  CHECK(m.configure(config) == ReferenceModelConfigError::kOk);
  m.reset(R(0), R(0));
  return m;
}

double wrap(double a) {
  return std::remainder(a, 2 * kPi);
}

}  // namespace

TEST_GROUP(ReferenceModel){};

TEST(ReferenceModel, CriticallyDampedStepSettlesMonotonicallyWithoutOvershoot) {
  HeadingReferenceModel m = model(0.5, 1.0);
  double previous = 0.0;
  double largest = 0.0;
  for (int k = 1; k <= 600; ++k) {
    const ReferenceOutput out = m.update(R(1), R(0), R(kDt));
    CHECK(out.angle_rad >= previous - 1e-7);
    previous = out.angle_rad;
    largest = std::fmax(largest, out.angle_rad);
    const double t = (k - 1) * kDt;  // the output is the reference at the call's time
    if (k == 21 || k == 41 || k == 81) {
      // Continuous critically damped response 1 - (1 + w t) exp(-w t), to discretisation.
      DOUBLES_EQUAL(1 - (1 + 0.5 * t) * std::exp(-0.5 * t), out.angle_rad, 0.02);
    }
  }
  CHECK(largest <= 1.0 + 1e-6);
  DOUBLES_EQUAL(1.0, previous, 1e-3);
  DOUBLES_EQUAL(0.0, m.state().rate_rps, 1e-3);
}

TEST(ReferenceModel, UnderdampedStepOvershootsAsExpected) {
  // The no-overshoot check above can fail: zeta = 0.3 overshoots by about
  // exp(-zeta pi / sqrt(1 - zeta^2)) = 37 %.
  HeadingReferenceModel m = model(0.5, 0.3);
  double largest = 0.0;
  for (int k = 0; k < 600; ++k) {
    largest = std::fmax(largest, m.update(R(1), R(0), R(kDt)).angle_rad);
  }
  DOUBLES_EQUAL(1.0 + std::exp(-0.3 * kPi / std::sqrt(1 - 0.09)), largest, 0.03);
}

TEST(ReferenceModel, DerivativesMatchFiniteDifferences) {
  HeadingReferenceModel m = model(0.8, 1.0);
  ReferenceOutput prev = m.state();
  ReferenceOutput prev2 = prev;
  double peak_rate = 0.0;
  for (int k = 1; k <= 400; ++k) {
    const double target = 0.8 * std::sin(0.3 * k * kDt);
    const ReferenceOutput out = m.update(R(target), R(0), R(kDt));
    // psi(k) - psi(k-1) = r(k) dt and r(k) - r(k-1) = a(k-1) dt: exact for this scheme.
    DOUBLES_EQUAL(out.rate_rps, (out.angle_rad - prev.angle_rad) / kDt, 1e-4);
    DOUBLES_EQUAL(prev.accel_rps2, (out.rate_rps - prev.rate_rps) / kDt, 1e-4);
    // Central differences agree to O(dt) with the derivatives at the middle sample.
    if (k >= 2) {
      const double central_rate = (out.angle_rad - prev2.angle_rad) / (2 * kDt);
      DOUBLES_EQUAL(prev.rate_rps, central_rate, 0.01);  // dt/2 * |a| with |a| < 0.2
    }
    peak_rate = std::fmax(peak_rate, std::fabs(out.rate_rps));
    prev2 = prev;
    prev = out;
  }
  CHECK(peak_rate > 0.1);  // the model did move
}

TEST(ReferenceModel, CrossingPlusMinusPiTakesTheShortWayRound) {
  HeadingReferenceModel m = model(0.5, 1.0);
  m.reset(R(170 * kDeg), R(0));
  double travelled = 0.0;
  double previous = 170 * kDeg;
  for (int k = 0; k < 600; ++k) {
    const ReferenceOutput out = m.update(R(-170 * kDeg), R(0), R(kDt));
    CHECK(out.rate_rps >= -1e-6);  // always turning right, through 180 deg
    CHECK(out.angle_rad > -kPi && out.angle_rad <= kPi);
    travelled += wrap(out.angle_rad - previous);
    previous = out.angle_rad;
  }
  DOUBLES_EQUAL(20 * kDeg, travelled, 1e-3);
  DOUBLES_EQUAL(-170 * kDeg, previous, 1e-3);

  m.reset(R(-170 * kDeg), R(0));
  for (int k = 0; k < 600; ++k) {
    CHECK(m.update(R(170 * kDeg), R(0), R(kDt)).rate_rps <= 1e-6);  // left, through 180
  }
  DOUBLES_EQUAL(170 * kDeg, m.state().angle_rad, 1e-3);
}

TEST(ReferenceModel, RateAndAccelerationLimitsHold) {
  HeadingReferenceModel m = model(0.5, 1.0, 0.1, 0.05);
  double peak_rate = 0.0;
  double peak_accel = 0.0;
  for (int k = 0; k < 600; ++k) {
    const ReferenceOutput out = m.update(R(2.5), R(0), R(kDt));
    peak_rate = std::fmax(peak_rate, std::fabs(out.rate_rps));
    peak_accel = std::fmax(peak_accel, std::fabs(out.accel_rps2));
  }
  DOUBLES_EQUAL(0.1, peak_rate, 1e-5);  // reached and never exceeded
  CHECK(peak_accel <= 0.05 + 1e-5);
  DOUBLES_EQUAL(2.5, m.state().angle_rad, 1e-2);
}

TEST(ReferenceModel, RampIsFollowedWithoutLagOnlyWithTheRateFeedforward) {
  const double rate = 0.06;  // 1.8 m/s on a 30 m circle
  HeadingReferenceModel with_ff = model(0.5, 1.0);
  HeadingReferenceModel without_ff = model(0.5, 1.0);
  double target = 0.0;
  for (int k = 1; k <= 400; ++k) {
    target = wrap(rate * k * kDt);
    (void)with_ff.update(R(target), R(rate), R(kDt));
    (void)without_ff.update(R(target), R(0), R(kDt));
  }
  DOUBLES_EQUAL(0.0, wrap(target - with_ff.output().angle_rad), 1e-4);
  // Textbook model: steady lag 2 zeta r / omega.
  DOUBLES_EQUAL(2 * 1.0 * rate / 0.5, wrap(target - without_ff.output().angle_rad), 0.01);
  DOUBLES_EQUAL(rate, with_ff.output().rate_rps, 1e-4);
}

TEST(ReferenceModel, AChangingTurnRateIsFollowedWithoutLagOnlyWithTheAccelerationFeedforward) {
  // A turn whose rate grows steadily: psi_d = a t^2 / 2, rate a t. With the rate alone the
  // model lags by a / omega^2 (e'' + 2 zeta omega e' + omega^2 e = a); with a fed forward too,
  // by nothing.
  const double accel = 0.001;  // rad/s^2, the helix's in the 0.25 m/s current
  HeadingReferenceModel with_accel = model(0.5, 1.0);
  HeadingReferenceModel rate_only = model(0.5, 1.0);
  double target = 0.0;
  for (int k = 0; k <= 300; ++k) {
    const double t = k * kDt;
    target = wrap(0.5 * accel * t * t);
    (void)with_accel.update(R(target), R(accel * t), R(kDt), R(accel));
    (void)rate_only.update(R(target), R(accel * t), R(kDt));
  }
  // (0.0038 at T = 0.1 s: the sampled model's lag differs from the continuous one by O(T).)
  DOUBLES_EQUAL(accel / (0.5 * 0.5), wrap(target - rate_only.output().angle_rad), 4e-4);
  // What is left with the feedforward is the sampling's O(T) (0.0002 rad, ahead): a twentieth.
  const double lag_rate_only = wrap(target - rate_only.output().angle_rad);
  CHECK(std::fabs(wrap(target - with_accel.output().angle_rad)) < 0.1 * lag_rate_only);
  DOUBLES_EQUAL(accel, with_accel.output().accel_rps2, 1e-5);
}

TEST(ReferenceModel, LargeStepsAreSubSteppedAndStayStable) {
  // omega dt = 2: a single Euler step would oscillate; sub-steps keep it monotonic.
  HeadingReferenceModel m = model(4.0, 1.0);
  double previous = 0.0;
  for (int k = 0; k < 50; ++k) {
    const double angle = m.update(R(1), R(0), R(0.5)).angle_rad;
    CHECK(angle >= previous - 1e-6);
    CHECK(angle <= 1.0 + 1e-6);
    previous = angle;
  }
  DOUBLES_EQUAL(1.0, previous, 1e-4);
}

TEST(ReferenceModel, FirstOutputIsTheResetStateWithTheAccelerationTowardsTheTarget) {
  HeadingReferenceModel m = model(0.5, 1.0);
  m.reset(R(0.2), R(0.05));
  const ReferenceOutput out = m.update(R(1.2), R(0), R(kDt));
  DOUBLES_EQUAL(0.2, out.angle_rad, 1e-7);
  DOUBLES_EQUAL(0.05, out.rate_rps, 1e-7);
  DOUBLES_EQUAL(0.25 * 1.0 - 2 * 0.5 * 0.05, out.accel_rps2, 1e-6);  // w^2 e - 2 z w r
  DOUBLES_EQUAL(0.05 + 0.2 * kDt, m.state().rate_rps, 1e-6);
  DOUBLES_EQUAL(0.2 + (0.05 + 0.2 * kDt) * kDt, m.state().angle_rad, 1e-6);
}

TEST(ReferenceModel, NonPositiveStepLeavesTheStateAlone) {
  HeadingReferenceModel m = model(0.5, 1.0);
  (void)m.update(R(1), R(0), R(kDt));
  const ReferenceOutput last = m.output();
  const ReferenceOutput state = m.state();
  const ReferenceOutput out = m.update(R(1), R(0), R(0));
  DOUBLES_EQUAL(last.angle_rad, out.angle_rad, 0.0);
  DOUBLES_EQUAL(last.accel_rps2, out.accel_rps2, 0.0);
  DOUBLES_EQUAL(state.angle_rad, m.state().angle_rad, 0.0);
  DOUBLES_EQUAL(state.rate_rps, m.state().rate_rps, 0.0);
}

TEST(ReferenceModel, BadConfigurationIsRefused) {
  ReferenceModelConfig config;
  config.natural_frequency_rps = R(0);
  CHECK(validate(config) == ReferenceModelConfigError::kBadNaturalFrequency);
  config = ReferenceModelConfig{};
  config.damping_ratio = R(-1);
  CHECK(validate(config) == ReferenceModelConfigError::kBadDamping);
  config = ReferenceModelConfig{};
  config.max_rate_rps = R(-0.1);
  CHECK(validate(config) == ReferenceModelConfigError::kBadRateLimit);
  config = ReferenceModelConfig{};
  config.max_accel_rps2 = R(-0.1);
  CHECK(validate(config) == ReferenceModelConfigError::kBadAccelLimit);
}
