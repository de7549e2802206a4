// The navigation sample on the wire and back: encode_navigation (the sample as the seven NAV
// frames, the simulator's and auv-fw's stand-in side) against CanNavigationInput (the node's
// side), written beside each other in can_navigation_input.*. Every field arrives in its
// own place within half its wire resolution, with the origin and each part's validity.
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "firmware/node/can_navigation_input.hpp"
#include "firmware/protocol/tx_sequencer.hpp"
#include "hal/loopback/ram_freshness_store.hpp"
#include "tests/support/bus_key.hpp"
#include "tests/support/real_value.hpp"

// CppUTest last: its leak-detection macros redefine new.
#include <CppUTest/TestHarness.h>

using namespace auv;

namespace {

/// The sample through the frames into a fresh input.
hal::NavReading round_trip(const core::NavSample& n, std::int32_t north_km, std::int32_t east_km,
                           std::size_t& frames) {
  hal::RamFreshnessStore freshness;
  protocol::TxSequencer tx(auv::test::test_bus_key(), freshness, protocol::Node::Sim);
  std::vector<protocol::CanFrame> sent;
  node::encode_navigation(tx, n, north_km, east_km,
                          [&](const protocol::CanFrame& f) { sent.push_back(f); });
  frames = sent.size();
  node::CanNavigationInput input;
  for (const protocol::CanFrame& f : sent) {
    CHECK_TRUE(input.accept(f));
  }
  return input.take();
}

float uniform(std::mt19937& g, float lo, float hi) {
  return std::uniform_real_distribution<float>(lo, hi)(g);
}

}  // namespace

// Within half the wire's step, plus the float's own rounding at that magnitude (two ulps).
#define CHECK_NEAR(expected, actual, half_step)                       \
  DOUBLES_EQUAL(auv::test::value(expected), auv::test::value(actual), \
                (half_step) + 2.4e-7 * std::fabs(auv::test::value(expected)))

TEST_GROUP(NavFrames){};

TEST(NavFrames, EveryFieldComesBackInItsPlaceWithinHalfItsResolution) {
  std::mt19937 g(20261223);
  constexpr double kMetre = 0.0005;    // half of 1 mm (m, m/s fields)
  constexpr double kRadian = 0.00005;  // half of 1e-4 rad (rad, rad/s fields)
  for (int k = 0; k < 500; ++k) {
    core::NavSample n;
    n.valid = true;
    n.north_m = auv::test::real(uniform(g, -1500.0f, 1500.0f));
    n.east_m = auv::test::real(uniform(g, -1500.0f, 1500.0f));
    n.depth_m = auv::test::real(uniform(g, 0.0f, 120.0f));
    n.roll_rad = auv::test::real(uniform(g, -3.14f, 3.14f));
    n.pitch_rad = auv::test::real(uniform(g, -1.5f, 1.5f));
    n.yaw_rad = auv::test::real(uniform(g, -3.14f, 3.14f));
    n.surge_mps = auv::test::real(uniform(g, -3.0f, 3.0f));
    n.sway_mps = auv::test::real(uniform(g, -3.0f, 3.0f));
    n.heave_mps = auv::test::real(uniform(g, -3.0f, 3.0f));
    n.roll_rate_rps = auv::test::real(uniform(g, -3.0f, 3.0f));
    n.pitch_rate_rps = auv::test::real(uniform(g, -3.0f, 3.0f));
    n.yaw_rate_rps = auv::test::real(uniform(g, -3.0f, 3.0f));
    n.ground_north_mps = auv::test::real(uniform(g, -3.0f, 3.0f));
    n.ground_east_mps = auv::test::real(uniform(g, -3.0f, 3.0f));
    n.ground_down_mps = auv::test::real(uniform(g, -3.0f, 3.0f));
    const auto north_km = static_cast<std::int32_t>(uniform(g, -1000.0f, 1000.0f));
    const auto east_km = static_cast<std::int32_t>(uniform(g, -1000.0f, 1000.0f));
    std::size_t frames = 0;
    const hal::NavReading r = round_trip(n, north_km, east_km, frames);
    LONGS_EQUAL(7, frames);
    CHECK_TRUE(r.complete());
    LONGS_EQUAL(hal::nav_part::kAll, r.valid);
    CHECK_TRUE(r.sample.valid);
    LONGS_EQUAL(north_km, r.origin_north_km);
    LONGS_EQUAL(east_km, r.origin_east_km);
    const hal::NavSample& m = r.sample;
    CHECK_NEAR(n.north_m, m.north_m, kMetre);
    CHECK_NEAR(n.east_m, m.east_m, kMetre);
    CHECK_NEAR(n.depth_m, m.depth_m, kMetre);
    CHECK_NEAR(n.roll_rad, m.roll_rad, kRadian);
    CHECK_NEAR(n.pitch_rad, m.pitch_rad, kRadian);
    CHECK_NEAR(n.yaw_rad, m.yaw_rad, kRadian);
    CHECK_NEAR(n.surge_mps, m.surge_mps, kMetre);
    CHECK_NEAR(n.sway_mps, m.sway_mps, kMetre);
    CHECK_NEAR(n.heave_mps, m.heave_mps, kMetre);
    CHECK_NEAR(n.roll_rate_rps, m.roll_rate_rps, kRadian);
    CHECK_NEAR(n.pitch_rate_rps, m.pitch_rate_rps, kRadian);
    CHECK_NEAR(n.yaw_rate_rps, m.yaw_rate_rps, kRadian);
    CHECK_NEAR(n.ground_north_mps, m.ground_north_mps, kMetre);
    CHECK_NEAR(n.ground_east_mps, m.ground_east_mps, kMetre);
    CHECK_NEAR(n.ground_down_mps, m.ground_down_mps, kMetre);
  }
}

TEST(NavFrames, AnInvalidSampleArrivesCompleteWithEveryPartInvalid) {
  core::NavSample n;
  n.valid = false;
  n.north_m = auv::test::real(12.0f);
  std::size_t frames = 0;
  const hal::NavReading r = round_trip(n, 3, -4, frames);
  CHECK_TRUE(r.complete());
  LONGS_EQUAL(0, r.valid);
  CHECK_FALSE(r.sample.valid);
}

TEST(NavFrames, APositionBeyondTheWiresRangeArrivesInvalidAloneNotSaturated) {
  core::NavSample n;
  n.valid = true;
  n.north_m = auv::test::real(9000.0f);  // beyond NAV_POSITION's +-8,388.607 m
  std::size_t frames = 0;
  const hal::NavReading r = round_trip(n, 0, 0, frames);
  CHECK_TRUE(r.complete());
  LONGS_EQUAL(hal::nav_part::kAll & ~hal::nav_part::kPosition, r.valid);
  CHECK_FALSE(r.sample.valid);
}
