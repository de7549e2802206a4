// Campaign statistics against hand-computed cases: nearest-rank quantiles and their order
// statistic intervals, Wilson intervals, Spearman's rank correlation.
#include <cmath>
#include <limits>
#include <vector>

#include "host_sim/campaign/campaign_report.hpp"
#include "host_sim/campaign/campaign_summary.hpp"

#include <CppUTest/TestHarness.h>

using namespace auv::sim::campaign;

TEST_GROUP(Statistics){};

TEST(Statistics, NearestRankQuantiles) {
  std::vector<double> v;
  for (int i = 1; i <= 100; ++i)
    v.push_back(i);
  DOUBLES_EQUAL(50, quantile(v, 0.50).value, 0);
  DOUBLES_EQUAL(95, quantile(v, 0.95).value, 0);
  DOUBLES_EQUAL(99, quantile(v, 0.99).value, 0);
  const std::vector<double> three = {1, 2, 3};
  DOUBLES_EQUAL(2, quantile(three, 0.5).value, 0);  // ceil(1.5) = 2nd
}

TEST(Statistics, QuantileIntervalsFromTheOrderStatistics) {
  // n = 500, p = 0.95: ranks 475 -+ 1.96 sqrt(23.75) = 475 -+ 9.55 -> [465, 486].
  std::vector<double> v;
  for (int i = 1; i <= 500; ++i)
    v.push_back(i);
  const Quantile q95 = quantile(v, 0.95);
  DOUBLES_EQUAL(475, q95.value, 0);
  DOUBLES_EQUAL(465, q95.low, 0);
  DOUBLES_EQUAL(486, q95.high, 0);
  // p = 0.99: 495 -+ 4.36 -> [490, 501]: beyond the sample, so no upper bound.
  const Quantile q99 = quantile(v, 0.99);
  DOUBLES_EQUAL(490, q99.low, 0);
  CHECK(std::isinf(q99.high));
}

TEST(Statistics, WilsonInterval) {
  // 8 of 10: centre (0.8 + 0.192) / 1.384 = 0.7168, half 0.2262 -> [0.490, 0.943].
  double lo = 0, hi = 0;
  wilson_interval(8, 10, lo, hi);
  DOUBLES_EQUAL(0.4902, lo, 5e-4);
  DOUBLES_EQUAL(0.9433, hi, 5e-4);
  wilson_interval(0, 20, lo, hi);
  DOUBLES_EQUAL(0.0, lo, 1e-12);
  DOUBLES_EQUAL(0.1611, hi, 5e-4);
}

TEST(Statistics, SpearmanOfMonotoneAndTiedData) {
  DOUBLES_EQUAL(1.0, spearman({1, 2, 3, 4}, {10, 20, 30, 1000}), 1e-12);
  DOUBLES_EQUAL(-1.0, spearman({1, 2, 3, 4}, {4, 3, 2, 1}), 1e-12);
  // x ranks 1 2 3 4 5, y = 1 3 2 5 4 -> d^2 = 0+1+1+1+1 = 4, rho = 1 - 6*4/(5*24) = 0.8.
  DOUBLES_EQUAL(0.8, spearman({1, 2, 3, 4, 5}, {1, 3, 2, 5, 4}), 1e-12);
  DOUBLES_EQUAL(0.0, spearman({1, 1, 1, 1}, {1, 2, 3, 4}), 1e-12);  // constant x
}
