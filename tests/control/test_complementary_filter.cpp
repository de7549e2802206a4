// The complementary filter, and the diving law's depth pre-filter against INS noise.
#include <CppUTest/TestHarness.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "firmware/core/complementary_filter.hpp"
#include "firmware/core/control/diving_controller.hpp"

using auv::core::ComplementaryFilter;
using auv::core::R;
using auv::core::Real;
using namespace auv::core::control;

namespace {

constexpr double kDt = 0.1;

}  // namespace

TEST_GROUP(ComplementaryFilter){};

TEST(ComplementaryFilter, StartsAtTheMeasurementAndAfterAReset) {
  ComplementaryFilter f;
  DOUBLES_EQUAL(3.0, f.update(R(3), R(1), R(0.3), R(kDt)), 0.0);
  f.reset();
  DOUBLES_EQUAL(-2.0, f.update(R(-2), R(0), R(0.3), R(kDt)), 0.0);
}

TEST(ComplementaryFilter, FollowsExactMeasurementsOfAMovingValue) {
  ComplementaryFilter f;
  double worst = 0.0;
  for (int k = 0; k < 3000; ++k) {
    const double t = k * kDt;
    const double x = 5.0 * std::sin(0.05 * t) + 0.1 * t;  // a dive of ~0.35 m/s at most
    const double rate = 0.25 * std::cos(0.05 * t) + 0.1;
    const double out = f.update(R(x), R(rate), R(0.3), R(kDt));
    if (k > 100)
      worst = std::fmax(worst, std::fabs(out - x));
  }
  // Euler's error, ~|d2x/dt2| dt / (2 k) = 0.0125 * 0.1 / 0.6 = 2 mm.
  CHECK(worst < 0.005);
}

TEST(ComplementaryFilter, PassesWhiteNoiseOnTheValueOnlyBelowItsCrossover) {
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 0.05);
  ComplementaryFilter f;
  double sum2 = 0.0;
  int n = 0;
  for (int k = 0; k < 20000; ++k) {
    const double out = f.update(R(10.0 + noise(rng)), R(0), R(0.3), R(kDt));
    if (k > 200) {
      sum2 += (out - 10.0) * (out - 10.0);
      ++n;
    }
  }
  // A first-order low-pass at k = 0.3 rad/s on white noise at 10 Hz: sigma sqrt(k dt / 2)
  // = 0.05 * 0.12 = 6 mm.
  const double rms = std::sqrt(sum2 / n);
  CHECK(rms < 0.009);
  CHECK(rms > 0.004);
}

TEST(ComplementaryFilter, TheDepthPreFilterKeepsDepthNoiseOffTheSternPlane) {
  // A level vehicle on depth, the INS giving the depth with 2 cm of white noise (nav grade):
  // how much does the stern plane move for the noise alone, with and without the filter?
  const auto stern_rms = [](Real filter_rps) {
    DivingControllerConfig config = DivingControllerConfig::tuned();
    config.depth_filter_rps = filter_rps;
    DivingController c;
    CHECK(c.configure(config) == ConfigError::kOk);
    std::mt19937 rng(11);
    std::normal_distribution<double> noise(0.0, 0.02);
    double sum2 = 0.0;
    for (int k = 0; k < 2000; ++k) {
      DivingController::Inputs in;
      in.depth_m = static_cast<Real>(10.0 + noise(rng));
      in.depth_ref_m = R(10);
      in.surge_mps = R(1.8);
      const double stern = c.update(in, R(kDt)).stern_plane_rad;
      sum2 += stern * stern;
    }
    return std::sqrt(sum2 / 2000.0);
  };
  const double without = stern_rms(R(0));
  const double with = stern_rms(R(0.3));
  std::printf(
      "\n  stern plane RMS for 2 cm of depth noise: %.4f rad without, %.4f rad with the filter",
      without, with);
  CHECK(without > 0.02);        // the law differentiates the noise twice
  CHECK(with < without / 4.0);  // the filter takes most of it out
}
