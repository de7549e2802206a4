// A day at sea on the survey range (issue 11 part 2; docs/protocol.md "Survey range"): the
// survey-150km scenario, 105 km north, a half circle, 45 km back in a 0.25 m/s cross current,
// flown in lockstep in this process for 23.6 h, by the node with the float core over the
// in-memory bus and by the node's fixed-point build on the fixed-point core (node::fx::Node,
// the Cortex-M3 image's code; host_sim/mission/fixed_node_host.hpp). Both fly
// it through the node's window of 2 km pieces near the vehicle, the navigation moving its grid
// origin with the vehicle. Checked: the mission completes (the node says so and the truth agrees),
// the truth track holds to the path all the way, the telemetry's progress is the truth's, and
// nothing the cores see goes beyond the range they carry.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "host_sim/mission/mission_runner.hpp"
#include "host_sim/mission/scenario.hpp"
#include "host_sim/mission/truth_track.hpp"

// CppUTest last: its leak-detection macros redefine new.
#include <CppUTest/TestHarness.h>

using namespace auv::sim;

namespace {

struct Day {
  MissionResult result;
  double farthest_m = 0.0;             ///< the truth from the mission's origin
  double widest_local_m = 0.0;         ///< the largest |north| or |east| the core was sent
  double worst_cross_m = 0.0;          ///< the truth, after the first 2 km
  double worst_depth_m = 0.0;          ///< the truth, after the first 2 km
  double worst_progress_m = 0.0;       ///< |telemetry - truth| of the progress
  double worst_progress_step_m = 0.0;  ///< the telemetry's progress stepping back
  int origin_moves = 0;
  double last_progress_m = 0.0;
};

Day fly(CoreKind core) {
  ScenarioResult loaded = load_scenario("survey-150km", AUV_SCENARIO_DIR);
  CHECK_TRUE(loaded.ok);
  MissionOptions o;
  o.core = core;
  Day d;
  const double length_m = TruthTrack(loaded.scenario.path).length_m();
  auv::node::GridOrigin origin{};
  bool first = true;
  d.result = run_mission(loaded.scenario, o, [&](const MissionTick& t) {
    d.farthest_m = std::max(d.farthest_m, std::hypot(t.truth.eta(0), t.truth.eta(1)));
    d.widest_local_m = std::max(
        {d.widest_local_m, std::fabs(double(t.nav.north_m)), std::fabs(double(t.nav.east_m))});
    if (!(t.nav_origin == origin)) {
      ++d.origin_moves;
      origin = t.nav_origin;
    }
    const double progress_m = t.autopilot.telemetry.progress_m;
    // Past the approach, and short of the end (where the truth's progress stops at the
    // path's length and its cross-track becomes the distance to the end point).
    if (t.track.progress_m > 2000.0 && t.track.progress_m < length_m - 1.0) {
      d.worst_cross_m = std::max(d.worst_cross_m, std::fabs(t.track.cross_track_m));
      d.worst_depth_m = std::max(d.worst_depth_m, std::fabs(t.track.depth_error_m));
      d.worst_progress_m = std::max(d.worst_progress_m, std::fabs(progress_m - t.track.progress_m));
    }
    if (!first) {
      d.worst_progress_step_m = std::max(d.worst_progress_step_m, d.last_progress_m - progress_m);
    }
    first = false;
    d.last_progress_m = progress_m;
  });
  std::printf(
      "\n  survey-150km, %s core: completed %d at %.0f s (%.2f h), %.1f km, farthest %.1f km, "
      "origin moved %d times, widest local %.0f m; truth cross-track max %.3f m, depth max "
      "%.3f m; telemetry progress within %.3f m of the truth, steps back at most %.3f m\n",
      core == CoreKind::kFixed ? "fixed" : "float", d.result.completed ? 1 : 0, d.result.end_time_s,
      d.result.end_time_s / 3600.0, d.result.final_progress_m / 1000.0, d.farthest_m / 1000.0,
      d.origin_moves, d.widest_local_m, d.worst_cross_m, d.worst_depth_m, d.worst_progress_m,
      d.worst_progress_step_m);
  return d;
}

void check_day(const Day& d) {
  STRCMP_EQUAL("", d.result.error.c_str());
  CHECK_TRUE(d.result.node_completed);
  CHECK_TRUE(d.result.completed);  // the truth at the path's end too
  CHECK_TRUE(d.result.path_length_m >= 150000.0);
  CHECK_TRUE(d.result.end_time_s >= 20.0 * 3600.0);  // a day: 23.6 h at the speed flown
  CHECK_TRUE(d.farthest_m >= 100000.0);
  // The navigation's origin followed the vehicle: every 1.5-2.5 km, so at least 60 times.
  CHECK_TRUE(d.origin_moves >= 60);
  CHECK_TRUE(d.widest_local_m <= 1600.0);
  // The truth track held to the path the whole day (measured: 3.0 cm at the half circle's
  // entry, both cores; 1 mm of depth).
  CHECK_TRUE(d.worst_cross_m <= 0.05);
  CHECK_TRUE(d.worst_depth_m <= 0.01);
  // Telemetry: the node's progress is the truth's (1 cm on the wire; navigation exact;
  // measured 3.2 cm).
  CHECK_TRUE(d.worst_progress_m <= 0.05);
  CHECK_TRUE(d.worst_progress_step_m <= 0.05);
  CHECK_TRUE(d.last_progress_m >= d.result.path_length_m - 1.0);
}

}  // namespace

TEST_GROUP(SurveySoak){};

TEST(SurveySoak, TheNodeWithTheFloatCoreFliesADayOfSurvey) {
  check_day(fly(CoreKind::kFloat));
}

TEST(SurveySoak, TheFixedPointCoreFliesADayOfSurvey) {
  check_day(fly(CoreKind::kFixed));
}
