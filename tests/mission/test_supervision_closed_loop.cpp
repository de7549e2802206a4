// Supervision in closed loop (node in the loop over the in-process bus, the plant, the
// uncertain bench's actuator faults): a stuck rudder trips the cross-track monitor, lost
// propulsion the progress monitor, and the ascent brings the vehicle to z < 0.5 m within the
// time docs/node.md states, within the attitude monitor's pitch limit. The scenario's
// [supervision] table is read, refused with its key, and reaches the node over the bus.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "host_sim/mission/mission_runner.hpp"
#include "host_sim/mission/scenario.hpp"

#include <CppUTest/TestHarness.h>

using namespace auv::sim;
namespace p = auv::protocol;

namespace {

// A survey leg: 300 m east at 10 m, a 30 m turn to the north, 300 m back west.
const char* kLegs = R"(
name = "supervised"
[start]
north_m = 0.0
east_m = 0.0
depth_m = 10.0
heading_deg = 90.0
surge_mps = 1.8
[mission]
surge_mps = 1.8
duration_s = 600.0
steady_from_s = 60.0
[[path]]
type = "line"
from = [0.0, 0.0, 10.0]
to = [0.0, 300.0, 10.0]
[[path]]
type = "arc"
centre_north_m = 30.0
centre_east_m = 300.0
radius_m = 30.0
start_bearing_deg = 180.0
sweep_deg = 180.0
direction = "counterclockwise"
depth_m = 10.0
[[path]]
type = "line"
from = [60.0, 300.0, 10.0]
to = [60.0, 0.0, 10.0]
)";

struct Flight {
  MissionResult result;
  double depth_at_abort_m = 0.0;
  double max_pitch_after_abort_deg = 0.0;
};

Flight fly(const std::string& extra) {
  const ScenarioResult s = load_scenario_text(std::string(kLegs) + extra, "supervised.toml");
  CHECK_TEXT(s.ok, s.error.c_str());
  Flight f;
  bool aborted = false;
  f.result = run_mission(s.scenario, MissionOptions{}, [&](const MissionTick& t) {
    if (t.node.mode == p::NodeMode::Abort) {
      if (!aborted) {
        aborted = true;
        f.depth_at_abort_m = t.truth.eta(2);
      }
      f.max_pitch_after_abort_deg =
          std::max(f.max_pitch_after_abort_deg, std::fabs(t.truth.eta(4)) * 180.0 / M_PI);
    }
  });
  fprintf(
      stderr,
      "end %.1f completed %d aborted %d reason %d at %.1f surface %.1f err '%s' progress %.1f\n",
      f.result.end_time_s, f.result.completed, f.result.aborted, (int)f.result.abort_reason,
      f.result.aborted_at_s, f.result.reached_surface_at_s, f.result.error.c_str(),
      f.result.final_progress_m);
  return f;
}

void check_ascent(const Flight& f) {
  CHECK_TEXT(f.result.reached_surface_at_s > 0.0, "the ascent did not reach z < 0.5 m");
  // docs/node.md: the controlled ascent takes at most 4 s per metre of depth plus 20 s.
  CHECK(f.result.reached_surface_at_s - f.result.aborted_at_s < 4.0 * f.depth_at_abort_m + 20.0);
  CHECK(f.max_pitch_after_abort_deg < 40.0);
  CHECK_FALSE(f.result.completed);
  DOUBLES_EQUAL(f.result.reached_surface_at_s, f.result.end_time_s, 1e-9);  // stopped there
}

}  // namespace

TEST_GROUP(SupervisionClosedLoop){};

TEST(SupervisionClosedLoop, TheLegsFlyWithoutAnAbort) {
  const Flight f = fly("");
  CHECK_FALSE(f.result.aborted);
  CHECK_TRUE(f.result.completed);
}

TEST(SupervisionClosedLoop, AStuckRudderTripsTheCrossTrackMonitorAndTheVehicleSurfaces) {
  // The rudder sticks hard over on the second half of the first turn: the vehicle circles
  // off its helix and is more than 25 m off within a minute.
  const Flight f =
      fly("[actuators]\nrudder_offset_deg = 0.0\nstuck_fin = \"rudder\"\n"
          "stuck_at_s = 150.0\n[supervision]\ncross_track_limit_m = 10.0\n"
          "cross_track_time_s = 20.0\n");
  CHECK_TRUE(f.result.aborted);
  CHECK_TRUE(f.result.abort_reason == p::AbortReason::CrossTrack);
  CHECK(f.result.aborted_at_s > 150.0 + 20.0);
  check_ascent(f);
}

TEST(SupervisionClosedLoop, LostPropulsionTripsTheProgressMonitorAndTheVehicleSurfaces) {
  const Flight f =
      fly("[actuators]\nstopped_propeller = \"both\"\nstopped_at_s = 30.0\n"
          "[supervision]\narm_tracking_after_s = 60.0\nprogress_min_m = 60.0\n");
  CHECK_TRUE(f.result.aborted);
  CHECK_TRUE(f.result.abort_reason == p::AbortReason::NoProgress);
  // Less than 1 m/s over a window that closes at 120, 180, ... s; the hull's quadratic drag
  // lets the vehicle coast for minutes.
  CHECK(f.result.aborted_at_s < 400.0);
  CHECK(std::fmod(f.result.aborted_at_s + 0.05, 60.0) < 0.1);
  // Without thrust the ascent cannot climb: the propellers are stopped. The node still flies
  // it (and reports it); this vehicle is neutrally buoyant, so it stays where it is.
  CHECK(f.result.reached_surface_at_s < 0.0);
}

TEST(SupervisionClosedLoop, TheScenariosLimitsReachTheNodeOverTheBus) {
  // The node boots with the defaults (as auv-fw does) and gets the table as parameters 9-22
  // before RUN: the mission time is off by default, so only a limit that arrived trips it.
  const Flight f = fly("[supervision]\nmission_time_s = 50.0\n");
  CHECK_TRUE(f.result.aborted);
  CHECK_TRUE(f.result.abort_reason == p::AbortReason::MissionTime);
  DOUBLES_EQUAL(50.1, f.result.aborted_at_s, 0.15);
  check_ascent(f);
}

TEST(SupervisionClosedLoop, TheSupervisionTableIsReadAndRefusedWithItsKey) {
  const ScenarioResult ok = load_scenario_text(
      std::string(kLegs) + "[supervision]\nmax_depth_m = 50\nbox_east_m = [-100, 100]\n", "s.toml");
  CHECK_TRUE(ok.ok);
  DOUBLES_EQUAL(50.0, ok.scenario.supervision.max_depth_m, 0.0);
  DOUBLES_EQUAL(-100.0, ok.scenario.supervision.box_east_min_m, 0.0);
  const ScenarioResult bad =
      load_scenario_text(std::string(kLegs) + "[supervision]\nmax_depth_m = -5\n", "s.toml");
  CHECK_FALSE(bad.ok);
  STRCMP_CONTAINS("s.toml: supervision:", bad.error.c_str());
  const ScenarioResult unknown =
      load_scenario_text(std::string(kLegs) + "[supervision]\nmax_dpeth_m = 5\n", "s.toml");
  CHECK_FALSE(unknown.ok);
  STRCMP_CONTAINS("supervision.max_dpeth_m", unknown.error.c_str());
}
