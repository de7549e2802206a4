// The fixed-point core behind the node (`--core fixed`, docs/fixed-point.md: the node's
// fixed-point build, node::fx::Node) against the float core on the paper's mission: it completes
// the path, and its steady (t >= 120 s) cross-track, depth and speed RMS are within 10 % of the
// float core's, or within 0.05 m, 0.05 m, 0.01 m/s when that is larger (issue 6); with and without
// current, adaptive and baseline.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <sstream>
#include <string>

#include "host_sim/mission/metrics.hpp"
#include "host_sim/mission/mission_output.hpp"
#include "host_sim/mission/mission_runner.hpp"
#include "host_sim/mission/scenario.hpp"

// CppUTest last: its leak-detection macros redefine new.
#include <CppUTest/TestHarness.h>

using namespace auv::sim;

namespace {

struct Flown {
  MissionResult result;
  ErrorMetrics steady;
  std::string log;
};

Flown fly(CoreKind core, auv::core::ControllerKind controller, auv::core::GainPreset gains,
          double current_mps) {
  ScenarioResult loaded = load_scenario("paper-spiral", AUV_SCENARIO_DIR);
  CHECK_TRUE(loaded.ok);
  Scenario& s = loaded.scenario;
  s.current.speed_mps = current_mps;
  s.current.direction_rad = std::numbers::pi / 2.0;
  MissionOptions o;
  o.core = core;
  o.controller = controller;
  o.gains = gains;
  Flown f;
  MetricsAccumulator steady(120.0);
  std::ostringstream log;
  f.result = run_mission(s, o, [&](const MissionTick& t) {
    steady.add(t);
    write_log_row(log, t);
  });
  f.steady = steady.result();
  f.log = log.str();
  return f;
}

/// |fixed - float| <= max(10 % of float, floor).
bool close(double fixed, double reference, double floor) {
  return std::fabs(fixed - reference) <= std::max(0.1 * reference, floor);
}

void compare(const char* name, auv::core::ControllerKind controller, double current_mps) {
  const Flown fl = fly(CoreKind::kFloat, controller, auv::core::GainPreset::kTuned, current_mps);
  const Flown fx = fly(CoreKind::kFixed, controller, auv::core::GainPreset::kTuned, current_mps);
  std::printf(
      "\n  %s, current %.2f m/s, steady RMS fixed / float: cross-track %.4f / %.4f m, depth "
      "%.4f / %.4f m, speed %.5f / %.5f m/s; completed at %.1f / %.1f s",
      name, current_mps, fx.steady.cross_track_rms_m, fl.steady.cross_track_rms_m,
      fx.steady.depth_rms_m, fl.steady.depth_rms_m, fx.steady.speed_rms_mps,
      fl.steady.speed_rms_mps, fx.result.end_time_s, fl.result.end_time_s);
  CHECK_TRUE(fl.result.completed);
  CHECK_TRUE(fx.result.completed);
  CHECK(fx.result.error.empty());
  CHECK_FALSE(fx.result.surfaced);
  CHECK(fx.steady.samples > 1500);
  CHECK(close(fx.steady.cross_track_rms_m, fl.steady.cross_track_rms_m, 0.05));
  CHECK(close(fx.steady.depth_rms_m, fl.steady.depth_rms_m, 0.05));
  CHECK(close(fx.steady.speed_rms_mps, fl.steady.speed_rms_mps, 0.01));
}

}  // namespace

TEST_GROUP(FixedCoreMission){};

TEST(FixedCoreMission, AdaptiveTunedWithCurrentIsWithinTheIssuesBoundsOfTheFloatCore) {
  compare("ann tuned", auv::core::ControllerKind::kAdaptive, 0.25);
}

TEST(FixedCoreMission, AdaptiveTunedWithoutCurrentIsWithinTheIssuesBoundsOfTheFloatCore) {
  compare("ann tuned", auv::core::ControllerKind::kAdaptive, 0.0);
}

TEST(FixedCoreMission, BaselineWithCurrentIsWithinTheIssuesBoundsOfTheFloatCore) {
  compare("pid", auv::core::ControllerKind::kBaseline, 0.25);
}

TEST(FixedCoreMission, PaperGainsCompleteThePath) {
  const Flown fx = fly(CoreKind::kFixed, auv::core::ControllerKind::kAdaptive,
                       auv::core::GainPreset::kPaper, 0.25);
  CHECK_TRUE(fx.result.completed);
  CHECK(fx.result.error.empty());
}

TEST(FixedCoreMission, ARunIsBitReproducible) {
  const Flown a = fly(CoreKind::kFixed, auv::core::ControllerKind::kAdaptive,
                      auv::core::GainPreset::kTuned, 0.25);
  const Flown b = fly(CoreKind::kFixed, auv::core::ControllerKind::kAdaptive,
                      auv::core::GainPreset::kTuned, 0.25);
  CHECK(a.log.size() > 100000);
  CHECK(a.log == b.log);
}

TEST(FixedCoreMission, TheFixedCoreBehindTheNodeTakesANavigationCutAsTheFloatOneDoes) {
  // The node's watchdog and failsafe are the same node code on either core: the cut engages
  // the failsafe 0.3 s after the last navigation and the operator's RUN resumes the mission.
  ScenarioResult loaded = load_scenario("paper-spiral", AUV_SCENARIO_DIR);
  CHECK_TRUE(loaded.ok);
  MissionOptions o;
  o.core = CoreKind::kFixed;
  o.nav_cut_at_s = 200.0;
  o.nav_cut_for_s = 1.0;
  const MissionResult r = run_mission(loaded.scenario, o, [](const MissionTick&) {});
  STRCMP_EQUAL("", r.error.c_str());
  CHECK_TRUE(r.completed);
  LONGS_EQUAL(1, r.failsafe_entries);
  DOUBLES_EQUAL(0.3, r.failsafe_at_s - r.last_nav_before_failsafe_s, 1e-6);
  DOUBLES_EQUAL(202.0, r.resumed_at_s, 1e-6);
}

TEST(FixedCoreMission, TheFixedCoreBehindTheNodeFliesAnUploadedMission) {
  // waypoints-3d is not built in: it is uploaded over ISO-TP, checked and windowed by the
  // node, and flown by the fixed-point core (corners rounded, the preview on).
  ScenarioResult loaded = load_scenario("waypoints-3d", AUV_SCENARIO_DIR);
  CHECK_TRUE(loaded.ok);
  MissionOptions o;
  o.core = CoreKind::kFixed;
  MetricsAccumulator whole(0.0);
  const MissionResult r =
      run_mission(loaded.scenario, o, [&](const MissionTick& t) { whole.add(t); });
  STRCMP_EQUAL("", r.error.c_str());
  CHECK_TRUE(r.completed);
  const ErrorMetrics m = whole.result();
  std::printf("\n  fixed core behind the node, waypoints-3d: cross-track RMS %.3f m, max %.2f m",
              m.cross_track_rms_m, m.cross_track_max_m);
  CHECK(m.cross_track_rms_m < 0.3);
}
