// The paper's mission in closed loop against the bounds of the autopilot issue:
// both ANN runs (no current, 0.25 m/s towards east) complete the path with steady
// (t >= 120 s) cross-track RMS <= 0.5 m, depth RMS <= 0.2 m, speed RMS <= 0.05 m/s; the
// runs are bit-reproducible; the paper gains and the baseline complete the path too.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <numbers>
#include <sstream>
#include <string>

#include "host_sim/mission/metrics.hpp"
#include "host_sim/mission/mission_output.hpp"
#include "host_sim/mission/mission_runner.hpp"
#include "host_sim/mission/scenario.hpp"
#include "host_sim/mission/track_compare.hpp"

// CppUTest last: its leak-detection macros redefine new.
#include <CppUTest/TestHarness.h>

using namespace auv::sim;

namespace {

struct Flown {
  MissionResult result;
  ErrorMetrics steady;
  std::string log;
};

Flown fly(auv::core::ControllerKind controller, auv::core::GainPreset gains, double current_mps,
          const char* propeller = "paper", double surge_mps = 1.8) {
  ScenarioResult loaded = load_scenario("paper-spiral", AUV_SCENARIO_DIR);
  CHECK_TRUE(loaded.ok);
  Scenario& s = loaded.scenario;
  s.propeller = propeller;
  s.surge_ref_mps = surge_mps;
  s.current.speed_mps = current_mps;
  s.current.direction_rad = std::numbers::pi / 2.0;
  MissionOptions o;
  o.controller = controller;
  o.gains = gains;
  Flown f;
  MetricsAccumulator steady(120.0);
  std::ostringstream log;
  log << log_header();
  f.result = run_mission(s, o, [&](const MissionTick& t) {
    steady.add(t);
    write_log_row(log, t);
  });
  f.steady = steady.result();
  f.log = log.str();
  return f;
}

std::string save(const std::string& name, const std::string& text) {
  const std::string path = (std::filesystem::temp_directory_path() / name).string();
  std::ofstream(path) << text;
  return path;
}

}  // namespace

TEST_GROUP(PaperMission){};

TEST(PaperMission, AnnTunedMeetsTheBoundsWithAndWithoutCurrent) {
  for (const double current : {0.0, 0.25}) {
    const Flown f =
        fly(auv::core::ControllerKind::kAdaptive, auv::core::GainPreset::kTuned, current);
    CHECK_TRUE(f.result.completed);
    CHECK_FALSE(f.result.surfaced);
    CHECK(f.steady.samples > 1500);
    CHECK(f.steady.cross_track_rms_m <= 0.5);
    CHECK(f.steady.depth_rms_m <= 0.2);
    CHECK(f.steady.speed_rms_mps <= 0.05);
  }
}

TEST(PaperMission, TracksWithAndWithoutCurrentNearlyCoincide) {
  const Flown calm = fly(auv::core::ControllerKind::kAdaptive, auv::core::GainPreset::kTuned, 0.0);
  const Flown current =
      fly(auv::core::ControllerKind::kAdaptive, auv::core::GainPreset::kTuned, 0.25);
  const std::string a = save("auv_track_calm.csv", calm.log);
  const std::string b = save("auv_track_current.csv", current.log);
  const TrackDifference d = compare_tracks(a, b, 100.0);
  std::remove(a.c_str());
  std::remove(b.c_str());
  CHECK_TRUE(d.ok);
  CHECK(d.samples > 1800);  // a 0.25 m grid over (565 - 100) m of shared progress
  // Each track is within 0.5 m RMS of the path, so together within 1 m of each other.
  CHECK(d.horizontal_rms_m < 1.0);
}

TEST(PaperMission, LockstepRunIsBitReproducible) {
  const Flown a = fly(auv::core::ControllerKind::kAdaptive, auv::core::GainPreset::kTuned, 0.25);
  const Flown b = fly(auv::core::ControllerKind::kAdaptive, auv::core::GainPreset::kTuned, 0.25);
  CHECK(a.log.size() > 100000);
  CHECK_TRUE(a.log == b.log);
}

TEST(PaperMission, StockPropellersFlyThroughTheNode) {
  // The published 1500 rpm limit (1.885 m/s top speed): 1.5 m/s leaves thrust for the turn.
  // The node must hand the speed laws the stock thrust limits, or the autopilot refuses
  // its configuration and the mission never starts.
  const Flown f =
      fly(auv::core::ControllerKind::kAdaptive, auv::core::GainPreset::kTuned, 0.0, "stock", 1.5);
  CHECK_TRUE(f.result.configured);
  CHECK_TRUE(f.result.completed);
  CHECK(f.steady.cross_track_rms_m <= 0.5);
}

TEST(PaperMission, PaperGainsAndBaselineAlsoCompleteThePath) {
  // Recorded, not bounded: the paper's diving gains saturate the stern plane on this plant
  // (docs/autopilot.md); the baseline is the comparison.
  CHECK_TRUE(fly(auv::core::ControllerKind::kAdaptive, auv::core::GainPreset::kPaper, 0.25)
                 .result.completed);
  CHECK_TRUE(fly(auv::core::ControllerKind::kBaseline, auv::core::GainPreset::kTuned, 0.25)
                 .result.completed);
}
