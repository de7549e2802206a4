// Mission monitors: each trips on its own condition at the tick the limits give, and not
// before; the first reason sticks until reset; bad limits are refused.
#include <CppUTest/TestHarness.h>

#include <cmath>
#include <cstring>

#include "firmware/node/mission_monitor.hpp"
#include "tests/support/real_value.hpp"

using auv::node::AbortReason;
using auv::node::MissionMonitor;
using auv::node::MonitorInputs;
using auv::node::MonitorLimits;
using Large = auv::core::LargeReal;
using auv::test::value;

namespace {

/// A monitor input from a float (the float build's value exactly; the fixed build's Q23.8).
Large large(float x) {
  return auv::test::real<Large>(x);
}
auv::core::Real fine(float x) {
  return auv::test::real(x);
}

constexpr float kTickS = 0.1f;

/// A vehicle on the path, making 1.8 m/s of progress, at 10 m depth.
MonitorInputs on_track(int tick) {
  MonitorInputs in;
  in.run_time_s = large(static_cast<float>(tick) * kTickS);
  in.navigation = true;
  in.progress_m = large(1.8f * static_cast<float>(value(in.run_time_s)));
  in.depth_m = fine(10.0f);
  return in;
}

/// The first tick (from 0) at which the monitor trips with inputs(k), or -1 within `ticks`.
template <class Inputs>
int first_trip(MissionMonitor& m, int ticks, Inputs inputs, AbortReason& reason) {
  for (int k = 0; k < ticks; ++k) {
    reason = m.update(inputs(k));
    if (reason != AbortReason::None) {
      return k;
    }
  }
  return -1;
}

}  // namespace

TEST_GROUP(MissionMonitor){};

TEST(MissionMonitor, AVehicleOnItsPathNeverTrips) {
  MissionMonitor m;
  AbortReason reason = AbortReason::None;
  LONGS_EQUAL(-1, first_trip(m, 20000, on_track, reason));
}

TEST(MissionMonitor, CrossTrackTripsOnlyAfterItsTimeAboveTheLimit) {
  MonitorLimits l;
  l.arm_tracking_after_s = 0.0f;
  l.cross_track_limit_m = 10.0f;
  l.cross_track_time_s = 30.0f;
  MissionMonitor m(l);
  AbortReason reason = AbortReason::None;
  // 12 m off from tick 50 (5 s): above the limit for more than 30 s first at tick 351.
  const int k = first_trip(
      m, 1000,
      [](int t) {
        MonitorInputs in = on_track(t);
        in.cross_track_m = fine(t >= 50 ? -12.0f : 0.5f);
        return in;
      },
      reason);
  LONGS_EQUAL(351, k);
  CHECK(reason == AbortReason::CrossTrack);
}

TEST(MissionMonitor, ABriefReturnInsideTheLimitRestartsTheCrossTrackTime) {
  MonitorLimits l;
  l.arm_tracking_after_s = 0.0f;
  l.cross_track_limit_m = 10.0f;
  l.cross_track_time_s = 30.0f;
  MissionMonitor m(l);
  AbortReason reason = AbortReason::None;
  // Off by 12 m except one tick back on track every 25 s: never 30 s in a row.
  LONGS_EQUAL(-1, first_trip(
                      m, 3000,
                      [](int t) {
                        MonitorInputs in = on_track(t);
                        in.cross_track_m = fine(t % 250 == 0 ? 0.0f : 12.0f);
                        return in;
                      },
                      reason));
}

TEST(MissionMonitor, NoProgressTripsAtTheEndOfTheFirstWindowThatFallsShort) {
  MonitorLimits l;
  l.arm_tracking_after_s = 0.0f;
  l.progress_window_s = 60.0f;
  l.progress_min_m = 10.0f;
  MissionMonitor m(l);
  AbortReason reason = AbortReason::None;
  // 1.8 m/s for 100 s, then 0.1 m/s (a stopped propeller, drifting): the window that opens
  // at 60 s has 40 s x 1.8 + 20 s x 0.1 = 74 m, the one from 120 s has 6 m: trips at 180 s.
  const int k = first_trip(
      m, 5000,
      [](int t) {
        MonitorInputs in = on_track(t);
        const auto time_s = static_cast<float>(value(in.run_time_s));
        in.progress_m = large(time_s <= 100.0f ? 1.8f * time_s : 180.0f + 0.1f * (time_s - 100.0f));
        return in;
      },
      reason);
  LONGS_EQUAL(1800, k);
  CHECK(reason == AbortReason::NoProgress);
}

TEST(MissionMonitor, OperationalLimitsTripAtOnce) {
  struct Case {
    AbortReason expected;
    void (*spoil)(MonitorInputs&);
  };
  const Case cases[] = {
      {AbortReason::Depth, [](MonitorInputs& in) { in.depth_m = fine(120.5f); }},
      {AbortReason::OperatingBox, [](MonitorInputs& in) { in.east_m = large(501.0f); }},
      {AbortReason::Attitude, [](MonitorInputs& in) { in.pitch_rad = fine(-0.70f); }},
      {AbortReason::Attitude, [](MonitorInputs& in) { in.roll_rad = fine(0.70f); }},
  };
  for (const Case& c : cases) {
    MonitorLimits l;
    l.box_north_min_m = -500.0f;
    l.box_north_max_m = 500.0f;
    l.box_east_min_m = -500.0f;
    l.box_east_max_m = 500.0f;
    MissionMonitor m(l);
    for (int k = 0; k < 10; ++k) {
      CHECK(m.update(on_track(k)) == AbortReason::None);
    }
    MonitorInputs bad = on_track(10);
    c.spoil(bad);
    CHECK(m.update(bad) == c.expected);
  }
}

TEST(MissionMonitor, MissionTimeAndNavigationLossTripWithoutAReading) {
  MonitorLimits l;
  l.mission_time_s = 100.0f;
  MissionMonitor m(l);
  MonitorInputs in;
  in.navigation = false;
  in.run_time_s = large(100.0f);
  CHECK(m.update(in) == AbortReason::None);
  in.run_time_s = large(100.1f);
  CHECK(m.update(in) == AbortReason::MissionTime);

  MissionMonitor lost;  // defaults: navigation lost for more than 10 s
  in.run_time_s = large(50.0f);
  in.navigation_lost_s = large(10.0f);
  CHECK(lost.update(in) == AbortReason::None);
  in.navigation_lost_s = large(10.1f);
  CHECK(lost.update(in) == AbortReason::NavigationLost);
}

TEST(MissionMonitor, TheFirstReasonStaysUntilReset) {
  MissionMonitor m;
  MonitorInputs deep = on_track(1);
  deep.depth_m = fine(500.0f);
  CHECK(m.update(deep) == AbortReason::Depth);
  MonitorInputs rolled = on_track(2);
  rolled.roll_rad = fine(1.5f);
  CHECK(m.update(rolled) == AbortReason::Depth);
  CHECK(m.tripped() == AbortReason::Depth);
  m.reset();
  CHECK(m.update(on_track(3)) == AbortReason::None);
}

TEST(MissionMonitor, TrackingIsWatchedOnlyOnceArmed) {
  MonitorLimits l;  // armed after 120 s; 25 m for 60 s
  MissionMonitor m(l);
  AbortReason reason = AbortReason::None;
  // 40 m off and no progress from the start: the window and the timer open at 120 s, the
  // progress window closes at 180 s first.
  const int k = first_trip(
      m, 5000,
      [](int t) {
        MonitorInputs in = on_track(t);
        in.cross_track_m = fine(40.0f);
        in.progress_m = large(0.0f);
        return in;
      },
      reason);
  LONGS_EQUAL(1800, k);
  CHECK(reason == AbortReason::NoProgress);
}

TEST(MissionMonitor, MonitorsAtZeroAreOff) {
  MonitorLimits l;
  l.cross_track_time_s = 0.0f;
  l.progress_window_s = 0.0f;
  l.max_depth_m = 0.0f;
  l.max_roll_rad = 0.0f;
  l.max_pitch_rad = 0.0f;
  MissionMonitor m(l);
  MonitorInputs in = on_track(5000);
  in.cross_track_m = fine(99.0f);
  in.progress_m = large(0.0f);
  in.depth_m = fine(999.0f);
  in.roll_rad = fine(3.0f);
  in.pitch_rad = fine(1.5f);
  for (int k = 0; k < 2000; ++k) {
    in.run_time_s = large(static_cast<float>(k) * kTickS);
    CHECK(m.update(in) == AbortReason::None);
  }
}

TEST(MissionMonitor, BadLimitsAreRefusedWithAReason) {
  STRCMP_EQUAL("", auv::node::validate(MonitorLimits{}));
  MonitorLimits negative;
  negative.max_depth_m = -1.0f;
  CHECK(std::strlen(auv::node::validate(negative)) > 0);
  MonitorLimits nan;
  nan.cross_track_time_s = std::nanf("");
  CHECK(std::strlen(auv::node::validate(nan)) > 0);
  MonitorLimits box;
  box.box_east_min_m = 10.0f;
  box.box_east_max_m = -10.0f;
  STRCMP_EQUAL("the operating box has a minimum above its maximum", auv::node::validate(box));
}

TEST(MissionMonitor, ALimitOfZeroTurnsItsMonitorOff) {
  // Each limit alone can switch its monitor off, so that the limits can be set one at a time
  // over the bus (node parameters 9-22) without an order that passes through a refusal.
  MonitorInputs in;
  in.navigation = true;
  in.run_time_s = large(200.0f);
  in.cross_track_m = fine(30.0f);  // beyond the default 25 m
  in.progress_m = large(0.0f);     // and no progress
  for (const int off : {0, 1, 2, 3}) {
    MonitorLimits l;
    l.cross_track_time_s = 1.0f;
    l.progress_window_s = 5.0f;
    if (off == 0)
      l.cross_track_limit_m = 0.0f;
    if (off == 1)
      l.cross_track_time_s = 0.0f;
    if (off == 2)
      l.progress_min_m = 0.0f;
    if (off == 3)
      l.progress_window_s = 0.0f;
    STRCMP_EQUAL("", auv::node::validate(l));
    MissionMonitor m(l);
    AbortReason first = AbortReason::None;
    for (int k = 0; k < 100 && first == AbortReason::None; ++k) {
      in.run_time_s = large(200.0f + 0.1f * static_cast<float>(k));
      first = m.update(in);
    }
    // The other monitor still trips: progress when cross-track is off, and the reverse.
    CHECK(first == (off < 2 ? AbortReason::NoProgress : AbortReason::CrossTrack));
  }
}

TEST(MissionMonitor, ALimitBelowTheFormatsStepIsOnNotOff) {
  // 1 ms of lost navigation (the fixed build's Q23.8 step is 3.9 ms): the monitor is on, and
  // trips on the first tick of failsafe.
  MonitorLimits l;
  l.navigation_lost_time_s = 0.001f;
  MissionMonitor m(l);
  MonitorInputs in;
  in.navigation = false;
  in.run_time_s = large(50.0f);
  in.navigation_lost_s = large(0.1f);
  CHECK(m.update(in) == AbortReason::NavigationLost);
}
