// Arc entries flown, not lagged (issue 10's guidance, shared by both autopilots): the
// lawnmower (150 m legs joined by 25 m half circles, no current) through the node. The
// curvature steps from 0 to 1/25 m where a leg meets an arc, and the yaw rate takes ~5 s to
// build at full rudder; with the turn-rate feedforward taking the curvature at the closest
// point the vehicle enters each half circle behind it (steady cross-track RMS 0.67 m ann,
// 0.71 m pid). With the default preview (guidance_defaults::kTurnPreview_s, 2.5 s of
// travel, eased with 0.8 of it) the turn starts and ends in time: 0.067 m ann, 0.084 m pid.
#include <cstdio>

#include "firmware/core/guidance/guidance_defaults.hpp"
#include "host_sim/mission/metrics.hpp"
#include "host_sim/mission/mission_runner.hpp"
#include "host_sim/mission/scenario.hpp"

// CppUTest last: its leak-detection macros redefine new.
#include <CppUTest/TestHarness.h>

using namespace auv::sim;
using auv::core::ControllerKind;

namespace {

struct Flown {
  MissionResult result;
  ErrorMetrics steady;
};

Flown fly(ControllerKind controller, double turn_preview_s) {
  ScenarioResult loaded = load_scenario("lawnmower", AUV_SCENARIO_DIR);
  CHECK_TRUE_TEXT(loaded.ok, loaded.error.c_str());
  Scenario& s = loaded.scenario;
  CHECK_EQUAL(0.0, s.current.speed_mps);
  CHECK_EQUAL(0.0, s.corner_radius_m);  // the legs meet the arcs tangentially: nothing to round
  s.turn_preview_s = turn_preview_s;
  MissionOptions o;
  o.controller = controller;
  MetricsAccumulator steady(s.steady_from_s);  // every arc entry after 120 s counts
  Flown f;
  f.result = run_mission(s, o, [&](const MissionTick& t) { steady.add(t); });
  f.steady = steady.result();
  std::printf("\n  lawnmower %s, preview %.1f s: steady cross-track RMS %.3f m, max %.3f m",
              controller == ControllerKind::kAdaptive ? "ann" : "pid", turn_preview_s,
              f.steady.cross_track_rms_m, f.steady.cross_track_max_m);
  return f;
}

void check_previewed(const Flown& f) {
  CHECK_TRUE(f.result.completed);
  CHECK_TRUE(f.steady.samples > 2000);        // 120 s .. 364 s at 10 Hz
  CHECK(f.steady.cross_track_rms_m <= 0.1);   // measured 0.067-0.084 m
  CHECK(f.steady.cross_track_max_m <= 0.45);  // measured 0.32-0.34 m, after the arc exits
}

}  // namespace

TEST_GROUP(ArcEntries){};

TEST(ArcEntries, ScenariosPreviewTheTurnByDefault) {
  ScenarioResult loaded = load_scenario("lawnmower", AUV_SCENARIO_DIR);
  CHECK_TRUE_TEXT(loaded.ok, loaded.error.c_str());
  DOUBLES_EQUAL(auv::core::guidance_defaults::kTurnPreview_s, loaded.scenario.turn_preview_s, 0.0);
  DOUBLES_EQUAL(2.5, auv::core::guidance_defaults::kTurnPreview_s, 0.0);
}

TEST(ArcEntries, AdaptiveEntersTheHalfCirclesOnThePath) {
  check_previewed(fly(ControllerKind::kAdaptive, auv::core::guidance_defaults::kTurnPreview_s));
}

TEST(ArcEntries, BaselineEntersTheHalfCirclesOnThePath) {
  check_previewed(fly(ControllerKind::kBaseline, auv::core::guidance_defaults::kTurnPreview_s));
}

TEST(ArcEntries, WithoutThePreviewTheVehicleEntersEachHalfCircleBehindIt) {
  const Flown f = fly(ControllerKind::kAdaptive, 0.0);
  CHECK_TRUE(f.result.completed);
  CHECK(f.steady.cross_track_rms_m > 0.5);  // measured 0.67 m
}
