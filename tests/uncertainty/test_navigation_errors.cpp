// The navigation error model against hand-computed cases: white noise statistics per
// channel, bias, latency in ticks, random-walk drift growth, drops and their cap.
#include <cmath>
#include <vector>

#include "host_sim/uncertainty/navigation_errors.hpp"

#include <CppUTest/TestHarness.h>

using namespace auv::sim;

namespace {

NavChannelValues truth_at(int k) {
  NavChannelValues v{};
  for (std::size_t c = 0; c < kNavChannelCount; ++c)
    v[c] = 0.01 * k + static_cast<double>(c);  // distinct per tick and channel
  v[static_cast<std::size_t>(NavChannel::kRoll)] = 0.1;
  v[static_cast<std::size_t>(NavChannel::kYaw)] = 0.2;
  return v;
}

}  // namespace

TEST_GROUP(NavigationErrors){};

TEST(NavigationErrors, ExactPassesTheTruth) {
  NavigationErrorModel m(NavigationErrors{}, 0.1);
  for (int k = 0; k < 50; ++k) {
    const NavOutput out = m.at_tick(k, truth_at(k));
    CHECK(out.send);
    for (std::size_t c = 0; c < kNavChannelCount; ++c)
      DOUBLES_EQUAL(truth_at(k)[c], out.values[c], 0.0);
  }
}

TEST(NavigationErrors, WhiteNoiseHasTheProfileSigmaPerChannel) {
  NavigationErrors e;
  CHECK(nav_profile_sigmas("mems-grade", e.white));
  NavigationErrorModel m(e, 0.1);
  const int n = 20000;
  std::vector<double> sum(kNavChannelCount, 0.0), sum2(kNavChannelCount, 0.0);
  double cross = 0.0;  // north x east: independent channels
  for (int k = 0; k < n; ++k) {
    const NavChannelValues t = truth_at(0);
    const NavOutput out = m.at_tick(k, t);
    for (std::size_t c = 0; c < kNavChannelCount; ++c) {
      double d = out.values[c] - t[c];
      sum[c] += d;
      sum2[c] += d * d;
    }
    cross += (out.values[0] - t[0]) * (out.values[1] - t[1]);
  }
  const NavChannelValues sigma = e.white.per_channel();
  for (std::size_t c = 0; c < kNavChannelCount; ++c) {
    const double mean = sum[c] / n, sd = std::sqrt(sum2[c] / n - mean * mean);
    DOUBLES_EQUAL(0.0, mean, 4.0 * sigma[c] / std::sqrt(n));
    DOUBLES_EQUAL(sigma[c], sd, 0.03 * sigma[c]);
  }
  DOUBLES_EQUAL(0.5, std::sqrt(sum2[0] / n), 0.015);  // the profile's 0.5 m position
  DOUBLES_EQUAL(0.0, cross / n / (sigma[0] * sigma[1]), 0.03);
}

TEST(NavigationErrors, SameSeedAndStreamSameNoiseOtherStreamOther) {
  NavigationErrors e;
  CHECK(nav_profile_sigmas("nav-grade", e.white));
  e.seed = 3;
  e.stream = 11;
  NavigationErrorModel a(e, 0.1), b(e, 0.1);
  e.stream = 12;
  NavigationErrorModel c(e, 0.1);
  int differ = 0;
  for (int k = 0; k < 100; ++k) {
    const NavOutput x = a.at_tick(k, truth_at(k)), y = b.at_tick(k, truth_at(k)),
                    z = c.at_tick(k, truth_at(k));
    DOUBLES_EQUAL(x.values[0], y.values[0], 0.0);
    differ += x.values[0] != z.values[0];
  }
  CHECK_EQUAL(100, differ);
}

TEST(NavigationErrors, BiasIsAddedAsIs) {
  NavigationErrors e;
  e.bias[static_cast<std::size_t>(NavChannel::kDepth)] = 0.25;
  e.bias[static_cast<std::size_t>(NavChannel::kYawRate)] = -0.001;
  NavigationErrorModel m(e, 0.1);
  const NavOutput out = m.at_tick(3, truth_at(3));
  DOUBLES_EQUAL(truth_at(3)[2] + 0.25, out.values[2], 1e-15);
  DOUBLES_EQUAL(truth_at(3)[11] - 0.001, out.values[11], 1e-15);
  DOUBLES_EQUAL(truth_at(3)[0], out.values[0], 0.0);
}

TEST(NavigationErrors, LatencyDelaysByWholeTicks) {
  NavigationErrors e;
  e.latency_ticks = 3;
  NavigationErrorModel m(e, 0.1);
  for (int k = 0; k < 20; ++k) {
    const NavOutput out = m.at_tick(k, truth_at(k));
    const int source = k < 3 ? 0 : k - 3;  // the first sample until there is an older one
    DOUBLES_EQUAL(truth_at(source)[0], out.values[0], 0.0);
    DOUBLES_EQUAL(truth_at(source)[14], out.values[14], 0.0);
  }
}

TEST(NavigationErrors, DriftIsARandomWalkWithVarianceSigmaSquaredTimesTime) {
  // sigma 0.05 m/sqrt(s) over 100 s: each axis' drift has variance 0.0025 * 100 = 0.25 m^2.
  NavigationErrors e;
  e.drift_m_per_sqrt_s = 0.05;
  const int runs = 400, ticks = 1001;
  double sum2 = 0.0, sum = 0.0;
  for (int r = 0; r < runs; ++r) {
    e.stream = static_cast<std::uint64_t>(r);
    NavigationErrorModel m(e, 0.1);
    NavOutput out;
    for (int k = 0; k < ticks; ++k)
      out = m.at_tick(k, truth_at(0));
    const double d = out.values[0] - truth_at(0)[0];
    DOUBLES_EQUAL(m.drift_north_m(), d, 1e-12);
    sum += d;
    sum2 += d * d;
  }
  const double var = sum2 / runs - (sum / runs) * (sum / runs);
  // The sample variance of 400 normals is within 15 % of the truth with > 99 % probability.
  DOUBLES_EQUAL(0.25, var, 0.25 * 0.15);
}

TEST(NavigationErrors, DropsAtTheRateAndNeverLongerThanTheCap) {
  NavigationErrors e;
  e.drop_rate = 0.2;
  e.max_consecutive_drops = 2;
  NavigationErrorModel m(e, 0.1);
  int dropped = 0, run = 0, longest = 0;
  const int n = 50000;
  for (int k = 0; k < n; ++k) {
    const bool sent = m.at_tick(k, truth_at(k)).send;
    dropped += !sent;
    run = sent ? 0 : run + 1;
    longest = run > longest ? run : longest;
  }
  CHECK_EQUAL(2, longest);
  // The cap sends the third of three drawn drops: rate 0.2 - about 0.2^3 * 0.8 ... below 0.2.
  const double rate = static_cast<double>(dropped) / n;
  CHECK(rate > 0.19 && rate < 0.201);
}
