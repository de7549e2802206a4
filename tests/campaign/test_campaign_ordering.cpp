// The ordering a small campaign must keep (issue 10: "the ANN ahead in depth under
// nav-grade noise"): 12 draws of the +-30 % vehicle with a nav-grade INS (white noise, 0-1
// tick of latency) in the paper's 0.25 m/s current from any direction, ann and pid paired
// by draw on the paper spiral. Before the diving law's depth pre-filter the ANN was behind
// in depth (median ratio 1.41 over 500 draws, docs/robustness.md): this fails then. And
// with a MEMS-grade INS: before the position pre-filter and the steering law's low-passed
// reference acceleration the ANN was behind in depth (1.81) and its rudder saturated 36.5 %
// of the spiral (pid 10 %). Since the steering law observes the yaw rate and adapts on the
// observer's error too (session 9) the ANN is ahead in cross-track as well: without those,
// these 12 draws gave a median cross-track ratio of 0.94 and 8 wins; with them 0.82 and 12.
// Since the speed law's basis sees the surge low-passed and the fins' drag is fed forward
// (session 10) the ANN's speed is ahead under MEMS-grade noise too: without those, these
// 12 draws gave a median speed ratio of 1.08 and 5 wins; with them 0.95 and 10.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "host_sim/campaign/campaign_runner.hpp"
#include "host_sim/campaign/campaign_spec.hpp"

// CppUTest last: its leak-detection macros redefine new.
#include <CppUTest/TestHarness.h>

using namespace auv::sim::campaign;

namespace {

constexpr int kDraws = 12;

const char* kSpec = R"(
[campaign]
name = "ordering"
seed = 3
draws = 12
scenarios = ["paper-spiral"]
baseline = "pid"
[[autopilot]]
name = "ann"
controller = "ann"
[[autopilot]]
name = "pid"
controller = "pid"
[model_error]
level = "pm30"
[navigation]
profile = "nav-grade"
latency_ticks = [0, 1]
[current]
speed_mps = 0.25
direction_deg = [0, 360]
)";

std::string with_profile(const char* profile) {
  std::string spec = kSpec;
  const std::string from = "profile = \"nav-grade\"";
  spec.replace(spec.find(from), from.size(), std::string("profile = \"") + profile + "\"");
  return spec;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return 0.5 * (v[(v.size() - 1) / 2] + v[v.size() / 2]);
}

}  // namespace

TEST_GROUP(CampaignOrdering){};

TEST(CampaignOrdering, TheAnnIsAheadInDepthAndCrossTrackUnderNavGradeNoise) {
  const auto path = std::filesystem::temp_directory_path() / "auv_campaign_ordering.toml";
  std::ofstream(path) << kSpec;
  const SpecResult loaded = load_campaign_spec(path.string(), AUV_SCENARIO_DIR);
  CHECK_TRUE_TEXT(loaded.ok, loaded.error.c_str());
  std::vector<double> ratios, cross_track_ratios;
  int wins = 0, cross_track_wins = 0;
  for (int draw = 0; draw < kDraws; ++draw) {
    const FlownRun ann = fly_run(loaded.spec, RunKey{draw, 0, 0});
    const FlownRun pid = fly_run(loaded.spec, RunKey{draw, 0, 1});
    CHECK_TRUE(ann.status == RunStatus::kOk && pid.status == RunStatus::kOk);
    const double ratio = ann.steady.depth_rms_m / pid.steady.depth_rms_m;
    ratios.push_back(ratio);
    wins += ratio < 1.0 ? 1 : 0;
    const double cross_track = ann.steady.cross_track_rms_m / pid.steady.cross_track_rms_m;
    cross_track_ratios.push_back(cross_track);
    cross_track_wins += cross_track < 1.0 ? 1 : 0;
    std::printf(
        "\n  draw %2d: depth RMS ann %.4f m, pid %.4f m (ratio %.2f); cross-track %.3f / %.3f m",
        draw, ann.steady.depth_rms_m, pid.steady.depth_rms_m, ratio, ann.steady.cross_track_rms_m,
        pid.steady.cross_track_rms_m);
  }
  const double m = median(ratios);
  const double m_cross_track = median(cross_track_ratios);
  std::printf(
      "\n  median depth ratio ann / pid %.2f, ann ahead in %d of %d draws; cross-track %.2f, "
      "ahead in %d",
      m, wins, kDraws, m_cross_track, cross_track_wins);
  CHECK_TRUE(m <= 0.6);
  CHECK_TRUE(wins >= kDraws - 2);
  CHECK_TRUE(m_cross_track <= 0.88);
  CHECK_TRUE(cross_track_wins >= kDraws - 2);
}

TEST(CampaignOrdering, UnderMemsGradeNoiseTheAnnIsLevelInDepthAheadInSpeedAndItsRudderMostlyFree) {
  const auto path = std::filesystem::temp_directory_path() / "auv_campaign_ordering_mems.toml";
  std::ofstream(path) << with_profile("mems-grade");
  const SpecResult loaded = load_campaign_spec(path.string(), AUV_SCENARIO_DIR);
  CHECK_TRUE_TEXT(loaded.ok, loaded.error.c_str());
  std::vector<double> ratios, speed_ratios;
  int speed_wins = 0;
  double ann_saturated = 0.0, pid_saturated = 0.0;
  for (int draw = 0; draw < kDraws; ++draw) {
    const FlownRun ann = fly_run(loaded.spec, RunKey{draw, 0, 0});
    const FlownRun pid = fly_run(loaded.spec, RunKey{draw, 0, 1});
    CHECK_TRUE(ann.status == RunStatus::kOk && pid.status == RunStatus::kOk);
    ratios.push_back(ann.steady.depth_rms_m / pid.steady.depth_rms_m);
    const double speed = ann.steady.speed_rms_mps / pid.steady.speed_rms_mps;
    speed_ratios.push_back(speed);
    speed_wins += speed < 1.0 ? 1 : 0;
    ann_saturated += ann.steady.rudder_saturated_fraction / kDraws;
    pid_saturated += pid.steady.rudder_saturated_fraction / kDraws;
    std::printf(
        "\n  draw %2d: depth RMS ann %.4f m, pid %.4f m; speed RMS ann %.4f, pid %.4f m/s; rudder "
        "saturated ann %.1f %%, pid %.1f %%",
        draw, ann.steady.depth_rms_m, pid.steady.depth_rms_m, ann.steady.speed_rms_mps,
        pid.steady.speed_rms_mps, 100.0 * ann.steady.rudder_saturated_fraction,
        100.0 * pid.steady.rudder_saturated_fraction);
  }
  const double m = median(ratios);
  const double m_speed = median(speed_ratios);
  std::printf(
      "\n  median depth ratio ann / pid %.2f; speed %.2f, ahead in %d; rudder saturated ann %.1f "
      "%%, pid %.1f %%",
      m, m_speed, speed_wins, 100.0 * ann_saturated, 100.0 * pid_saturated);
  CHECK_TRUE(m <= 1.3);
  CHECK_TRUE(ann_saturated <= 0.25);
  CHECK_TRUE(m_speed <= 1.0);
  CHECK_TRUE(speed_wins >= kDraws / 2);
}
