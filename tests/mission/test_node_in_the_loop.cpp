// The mission with the firmware node in the loop over CAN (in this process, over the
// loopback bus): the log holds what crossed the bus; a navigation cut engages the failsafe
// within 0.3 s and the mission resumes after the RUN command; paths that are not built in
// are uploaded as missions (ISO-TP) and fly, or are refused with the node's reason; bus
// errors are named.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include <stdlib.h>
#include <unistd.h>

#include "firmware/core/guidance/path_segment.hpp"
#include "firmware/protocol/enums.hpp"
#include "hal/loopback/ram_freshness_store.hpp"
#include "host_sim/mission/in_process_firmware.hpp"
#include "host_sim/mission/mission_output.hpp"
#include "host_sim/mission/mission_runner.hpp"
#include "host_sim/mission/scenario.hpp"
#include "tests/support/bus_key.hpp"

// CppUTest last: its leak-detection macros redefine new.
#include <CppUTest/TestHarness.h>

using namespace auv;
using namespace auv::sim;

namespace {

Scenario paper_spiral(double current_mps) {
  ScenarioResult loaded = load_scenario("paper-spiral", AUV_SCENARIO_DIR);
  CHECK_TRUE(loaded.ok);
  loaded.scenario.current.speed_mps = current_mps;
  loaded.scenario.current.direction_rad = std::numbers::pi / 2.0;
  return loaded.scenario;
}

Scenario straight_line() {
  Scenario s;
  s.name = "line";
  s.start_depth_m = 5.0;
  s.duration_s = 120.0;
  s.path.push_back(core::guidance::make_line({0, 0, 5}, {100, 0, 5}).segment);
  return s;
}

/// value (a float from the wire) is a whole number of steps, up to float rounding.
bool on_grid(double value, double step) {
  const double nearest = std::round(value / step) * step;
  return std::fabs(value - nearest) <= 1e-6 * std::max(1.0, std::fabs(value));
}

}  // namespace

TEST_GROUP(NodeInTheLoop){};

TEST(NodeInTheLoop, TheLogHoldsWhatCrossedTheBus) {
  std::vector<MissionTick> ticks;
  const MissionResult r = run_mission(paper_spiral(0.0), MissionOptions{},
                                      [&](const MissionTick& t) { ticks.push_back(t); });
  CHECK_TRUE(r.completed);
  CHECK(ticks.size() > 3000);
  for (const MissionTick& t : ticks) {
    // The wire's grids: errors at 1 mm, rpm at 1, fins at 0.2 mrad, progress at 1 mm.
    CHECK_TRUE(on_grid(t.autopilot.telemetry.cross_track_m, 0.001));
    CHECK_TRUE(on_grid(t.autopilot.telemetry.progress_m, 0.001));
    CHECK_TRUE(on_grid(t.autopilot.command.rpm_port, 1.0));
    CHECK_TRUE(on_grid(t.autopilot.command.rudder_rad, 2e-4));
    CHECK_TRUE(t.node.mode == protocol::NodeMode::Run);
  }
}

TEST(NodeInTheLoop, ASecondMissionOnTheSameNodeFliesLikeTheFirst) {
  // As a long-running auv-fw sees it: the simulator restarts its frame counters, the node
  // rejects the first frame of each stream once (in the session's IDLE tick) and then the
  // mission flies exactly as on a fresh node.
  Scenario s = paper_spiral(0.25);
  s.duration_s = 60.0;
  // The simulator's freshness goes on with the node it talks to (as a file would).
  const auto fly_on = [&](InProcessFirmware& fw, hal::RamFreshnessStore& freshness) {
    std::ostringstream log;
    (void)run_mission_on(fw, true, {auv::test::test_bus_key(), freshness}, s, MissionOptions{},
                         [&](const MissionTick& t) { write_log_row(log, t); });
    return log.str();
  };
  InProcessFirmware reused(CoreKind::kFloat, auv::test::kTestBusKeyBytes);
  hal::RamFreshnessStore reused_sim;
  const std::string first = fly_on(reused, reused_sim);
  const std::string second = fly_on(reused, reused_sim);
  InProcessFirmware fresh(CoreKind::kFloat, auv::test::kTestBusKeyBytes);
  hal::RamFreshnessStore fresh_sim;
  CHECK(first.size() > 50000);
  CHECK_TRUE(first == second);
  CHECK_TRUE(first == fly_on(fresh, fresh_sim));
  // The simulator's freshness went on from its store: no seal of the second run was stale.
  LONGS_EQUAL(0, reused.node().rx_counters().skipped_counter);
}

TEST(NodeInTheLoop, ANavigationCutEngagesTheFailsafeWithinThreeTicksAndTheMissionResumes) {
  MissionOptions o;
  o.nav_cut_at_s = 200.0;
  o.nav_cut_for_s = 1.0;
  std::vector<MissionTick> ticks;
  const MissionResult r =
      run_mission(paper_spiral(0.25), o, [&](const MissionTick& t) { ticks.push_back(t); });
  CHECK_TRUE(r.completed);
  LONGS_EQUAL(1, r.failsafe_entries);
  DOUBLES_EQUAL(199.9, r.last_nav_before_failsafe_s, 1e-6);
  // Within 0.3 s of the last fresh navigation, and not at once (the node holds 2 ticks).
  CHECK(r.failsafe_at_s - r.last_nav_before_failsafe_s <= 0.3 + 1e-6);
  CHECK(r.failsafe_at_s - r.last_nav_before_failsafe_s >= 0.3 - 1e-6);
  // Navigation is back at 201.0 s; the operator's RUN goes 1 s later, and only then does the
  // node leave the failsafe: fresh data alone did not.
  DOUBLES_EQUAL(202.0, r.run_command_at_s, 1e-6);
  DOUBLES_EQUAL(202.0, r.resumed_at_s, 1e-6);
  int failsafe_ticks = 0;
  for (const MissionTick& t : ticks) {
    if (t.node.mode != protocol::NodeMode::Failsafe) {
      continue;
    }
    ++failsafe_ticks;
    CHECK_TRUE((t.node.fault_bits & protocol::fault::kFailsafe) != 0);
    DOUBLES_EQUAL(0.0, t.autopilot.command.rpm_port, 0.0);
    DOUBLES_EQUAL(0.0, t.autopilot.command.rpm_stbd, 0.0);
    DOUBLES_EQUAL(0.0, t.autopilot.command.rudder_rad, 0.0);
    CHECK(t.autopilot.command.stern_rad < -0.25f);  // stern plane to rise
  }
  LONGS_EQUAL(18, failsafe_ticks);  // 200.2 .. 201.9 s
}

TEST(NodeInTheLoop, APathThatIsNotBuiltInFliesInThisProcess) {
  const MissionResult r = run_mission(straight_line(), MissionOptions{}, [](const MissionTick&) {});
  STRCMP_EQUAL("", r.error.c_str());
  CHECK_TRUE(r.completed);
}

TEST(NodeInTheLoop, APathTheNodeCannotFlyIsRefusedWithTheNodesReason) {
  // The upload goes to the node as to auv-fw on a real bus; its check answers.
  Scenario s = straight_line();
  core::guidance::ArcSpec tight;
  tight.centre_north_m = 100.0f;
  tight.centre_east_m = 10.0f;
  tight.radius_m = 10.0f;                 // the vehicle turns no tighter than 20 m
  tight.start_bearing_rad = -1.5707963f;  // (100, 0): where the line ends
  tight.sweep_rad = 1.5f;
  tight.depth_m = 5.0f;
  s.path.push_back(core::guidance::make_arc(tight).segment);
  const MissionResult r = run_mission(s, MissionOptions{}, [](const MissionTick&) {});
  CHECK_FALSE(r.configured);
  STRCMP_EQUAL(
      "the node refused the scenario's path: turn tighter than the vehicle can fly at segment 1",
      r.error.c_str());
}

TEST(NodeInTheLoop, AMissingCanInterfaceIsNamed) {
  MissionOptions o;
  o.bus = "nocan3";
  MissionResult r = run_mission(paper_spiral(0.0), o, [](const MissionTick&) {});
  CHECK_FALSE(r.configured);
  CHECK(r.error.find("needs --key FILE and --freshness FILE") != std::string::npos);
  char key_path[] = "/tmp/auv-key-XXXXXX";
  const int fd = mkstemp(key_path);  // mode 0600
  CHECK(fd >= 0);
  const char digits[] = "000102030405060708090a0b0c0d0e0f\n";
  CHECK(write(fd, digits, sizeof digits - 1) == static_cast<ssize_t>(sizeof digits - 1));
  close(fd);
  o.key_path = key_path;
  o.freshness_path = std::string(key_path) + ".fresh";
  r = run_mission(paper_spiral(0.0), o, [](const MissionTick&) {});
  unlink(key_path);
  CHECK_FALSE(r.configured);
  CHECK(r.error.find("cannot open CAN interface 'nocan3'") != std::string::npos);
}

TEST(NodeInTheLoop, RealTimeNeedsARealBus) {
  MissionOptions o;
  o.tick = TickSource::kRealtime;
  const MissionResult r = run_mission(paper_spiral(0.0), o, [](const MissionTick&) {});
  CHECK_FALSE(r.configured);
  CHECK(r.error.find("--tick realtime") != std::string::npos);
}

TEST(NodeInTheLoop, TheBaselineAndOtherParametersReachTheNode) {
  // The PID baseline has no adaptive state: its weight norms on the bus stay zero.
  MissionOptions o;
  o.controller = core::ControllerKind::kBaseline;
  o.gains = core::GainPreset::kTuned;
  Scenario s = paper_spiral(0.0);
  s.duration_s = 30.0;
  s.surge_ref_mps = 1.5;
  bool adaptive_seen = false;
  double surge_ref = 0.0;
  (void)run_mission(s, o, [&](const MissionTick& t) {
    adaptive_seen = adaptive_seen || t.autopilot.telemetry.speed_weight_norm != 0.0f;
    surge_ref = t.autopilot.telemetry.surge_ref_mps;
  });
  CHECK_FALSE(adaptive_seen);
  DOUBLES_EQUAL(1.5, surge_ref, 1e-6);
}
