// Ocean current: constant in NED, and the seeded Gauss-Markov variation (reproducible,
// bounded, reverting to the nominal value with the stated spread).
#include <cmath>
#include <numbers>

#include "host_sim/plant/ocean_current.hpp"

// CppUTest last: its leak-detection macros redefine new.
#include <CppUTest/TestHarness.h>

using namespace auv::sim;

namespace {
CurrentConfig varying(std::uint64_t seed) {
  CurrentConfig c;
  c.speed_mps = 0.25;
  c.direction_rad = std::numbers::pi / 2.0;
  c.varying = true;
  c.speed_time_constant_s = 50.0;
  c.speed_sigma_mps = 0.05;
  c.direction_time_constant_s = 50.0;
  c.direction_sigma_rad = 0.1;
  c.seed = seed;
  return c;
}
}  // namespace

TEST_GROUP(OceanCurrent){};

TEST(OceanCurrent, ConstantCurrentPointsWhereItFlows) {
  CurrentConfig c;
  c.speed_mps = 0.25;
  c.direction_rad = std::numbers::pi / 2.0;  // towards the east
  c.vertical_mps = 0.01;
  OceanCurrent current(c);
  current.advance(100.0);
  const Vec3 v = current.velocity_ned();
  DOUBLES_EQUAL(0.0, v.x(), 1e-12);
  DOUBLES_EQUAL(0.25, v.y(), 1e-12);
  DOUBLES_EQUAL(0.01, v.z(), 1e-12);
}

TEST(OceanCurrent, VaryingCurrentIsReproducibleForASeed) {
  OceanCurrent a(varying(7)), b(varying(7)), c(varying(8));
  bool differs = false;
  for (int i = 0; i < 1000; ++i) {
    a.advance(0.1);
    b.advance(0.1);
    c.advance(0.1);
    CHECK(a.speed_mps() == b.speed_mps());
    CHECK(a.direction_rad() == b.direction_rad());
    differs |= a.speed_mps() != c.speed_mps();
  }
  CHECK(differs);
}

TEST(OceanCurrent, VaryingCurrentHasTheStatedMeanAndSpread) {
  // Sampled every time constant the process is nearly uncorrelated (e^-1 = 0.37), so
  // 4000 samples give the mean to ~0.05 * sqrt(2.2 / 4000) = 1.2 mm/s (1 sigma) and the
  // standard deviation to ~3 %.
  OceanCurrent current(varying(3));
  double sum = 0.0, sum2 = 0.0, dir_sum = 0.0;
  const int n = 4000;
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < 500; ++k)
      current.advance(0.1);
    sum += current.speed_mps();
    sum2 += current.speed_mps() * current.speed_mps();
    dir_sum += current.direction_rad();
    CHECK(current.speed_mps() >= 0.0 && current.speed_mps() <= 1.0);
  }
  const double mean = sum / n;
  const double sd = std::sqrt(sum2 / n - mean * mean);
  DOUBLES_EQUAL(0.25, mean, 0.006);
  DOUBLES_EQUAL(0.05, sd, 0.006);
  DOUBLES_EQUAL(std::numbers::pi / 2.0, dir_sum / n, 0.012);
}

TEST(OceanCurrent, VaryingSpeedStaysInsideItsBounds) {
  CurrentConfig c = varying(11);
  c.speed_mps = 0.05;
  c.speed_sigma_mps = 0.2;  // would go negative often without the clamp
  c.max_speed_mps = 0.3;
  OceanCurrent current(c);
  for (int i = 0; i < 20000; ++i) {
    current.advance(0.1);
    CHECK(current.speed_mps() >= 0.0);
    CHECK(current.speed_mps() <= 0.3);
  }
}
