// Campaign specs and draws: levels, ranges, errors with file and key; a draw is a pure
// function of (seed, index), within its ranges, and replays through its scenario file.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include "host_sim/campaign/campaign_draw.hpp"
#include "host_sim/campaign/campaign_spec.hpp"

#include <CppUTest/TestHarness.h>

using namespace auv::sim;
using namespace auv::sim::campaign;

namespace {

const char* kSpec = R"(
[campaign]
name = "t"
seed = 5
draws = 50
scenarios = ["paper-spiral"]
[[autopilot]]
name = "ann"
controller = "ann"
[[autopilot]]
name = "pid"
controller = "pid"
[model_error]
level = "pm30"
thrust = [0.9, 1.0]
[navigation]
profile = "nav-grade"
latency_ticks = [0, 3]
[navigation.bias_sigma]
depth_m = 0.05
[current]
speed_mps = [0.1, 0.3]
direction_deg = [0, 360]
[actuators]
stuck_fin_probability = 0.5
stuck_at_s = [100, 200]
[initial]
heading_deg = [-10, 10]
)";

SpecResult load(const std::string& text) {
  static int n = 0;
  const auto path = std::filesystem::temp_directory_path() /
                    ("auv_campaign_spec_" + std::to_string(n++) + ".toml");
  std::ofstream(path) << text;
  return load_campaign_spec(path.string(), AUV_SCENARIO_DIR);
}

}  // namespace

TEST_GROUP(Spec){};

TEST(Spec, LevelsAndOverrides) {
  const SpecResult r = load(kSpec);
  CHECK_TRUE_TEXT(r.ok, r.error.c_str());
  const WorldSpec& w = r.spec.world;
  DOUBLES_EQUAL(0.7, w.added_mass.low, 1e-12);
  DOUBLES_EQUAL(1.3, w.linear_damping.high, 1e-12);
  DOUBLES_EQUAL(0.9, w.thrust.low, 1e-12);  // overridden
  DOUBLES_EQUAL(534.0, w.net_buoyancy_n.high, 1e-9);
  DOUBLES_EQUAL(0.01, w.cg_offset_z_m.high, 1e-12);
  CHECK_EQUAL(std::string("pid"), r.spec.baseline);  // the last by default
  WorldSpec pm10;
  CHECK(apply_model_level("pm10", pm10));
  DOUBLES_EQUAL(0.9, pm10.rudder.low, 1e-12);
  DOUBLES_EQUAL(178.0, pm10.net_buoyancy_n.high, 1e-9);
  CHECK(!apply_model_level("pm20", pm10));
}

TEST(Spec, ErrorsNameFileKeyAndProblem) {
  const SpecResult r = load(std::string(kSpec) + "\n[bogus]\nx = 1\n");
  CHECK(!r.ok);
  CHECK(r.error.find("auv_campaign_spec_") != std::string::npos);
  CHECK(r.error.find("bogus: unknown key") != std::string::npos);
  std::string text = kSpec;
  text.replace(text.find("[0.1, 0.3]"), 10, "[0.3, 0.1]");
  const SpecResult r2 = load(text);
  CHECK(r2.error.find("current.speed_mps: [low, high] must have low <= high") != std::string::npos);
  const SpecResult r3 =
      load("[campaign]\nname = \"x\"\ndraws = 3\nscenarios = [\"paper-spiral\"]\n");
  CHECK(r3.error.find("autopilot: missing") != std::string::npos);
}

TEST_GROUP(Draws){};

TEST(Draws, PureFunctionOfSeedAndIndexWithinTheRanges) {
  const SpecResult r = load(kSpec);
  CHECK_TRUE_TEXT(r.ok, r.error.c_str());
  const CampaignSpec& spec = r.spec;
  const Scenario& base = spec.scenarios[0];
  int stuck = 0;
  for (int i = 0; i < spec.draws; ++i) {
    const Scenario a = drawn_scenario(spec, base, spec.autopilots[0], i);
    const Scenario b = drawn_scenario(spec, base, spec.autopilots[1], i);
    DOUBLES_EQUAL(a.model_error.inertia, b.model_error.inertia, 0);  // paired: same world
    DOUBLES_EQUAL(a.current.direction_rad, b.current.direction_rad, 0);
    CHECK(a.model_error.inertia >= 0.7 && a.model_error.inertia <= 1.3);
    CHECK(a.model_error.thrust >= 0.9 && a.model_error.thrust <= 1.0);
    CHECK(a.current.speed_mps >= 0.1 && a.current.speed_mps <= 0.3);
    CHECK(a.navigation.latency_ticks >= 0 && a.navigation.latency_ticks <= 3);
    CHECK_EQUAL(static_cast<std::uint64_t>(i), a.navigation.stream);
    const double dh = (a.start_heading_rad - base.start_heading_rad) * 180.0 / std::numbers::pi;
    CHECK(dh >= -10.0 && dh <= 10.0);
    stuck += a.actuators.stuck_fin != FinId::kNone;
  }
  CHECK(stuck > 10 && stuck < 40);  // probability 0.5 over 50 draws
  const Scenario x = drawn_scenario(spec, base, spec.autopilots[0], 7);
  const Scenario y = drawn_scenario(spec, base, spec.autopilots[0], 8);
  CHECK(x.model_error.added_mass != y.model_error.added_mass);
}

TEST(Draws, LatencyTakesEveryIntegerOfItsRange) {
  const SpecResult r = load(kSpec);
  CHECK_TRUE_TEXT(r.ok, r.error.c_str());
  int seen[4] = {0, 0, 0, 0};
  for (int i = 0; i < r.spec.draws; ++i)
    ++seen[drawn_scenario(r.spec, r.spec.scenarios[0], r.spec.autopilots[0], i)
               .navigation.latency_ticks];
  for (const int s : seen)
    CHECK(s > 3);
}

TEST(Draws, TheScenarioFileParsesToTheDrawnScenario) {
  const SpecResult r = load(kSpec);
  CHECK_TRUE_TEXT(r.ok, r.error.c_str());
  const CampaignSpec& spec = r.spec;
  const std::string text = drawn_scenario_toml(spec, spec.scenarios[0], spec.autopilots[0], 3);
  const ScenarioResult parsed = load_scenario_text(text, "d.toml");
  CHECK_TRUE_TEXT(parsed.ok, parsed.error.c_str());
  const Scenario d = drawn_scenario(spec, spec.scenarios[0], spec.autopilots[0], 3);
  const Scenario& p = parsed.scenario;
  DOUBLES_EQUAL(d.model_error.linear_damping, p.model_error.linear_damping, 0);
  DOUBLES_EQUAL(d.navigation.bias[2], p.navigation.bias[2], 1e-15);
  CHECK_EQUAL(d.navigation.latency_ticks, p.navigation.latency_ticks);
  CHECK(d.actuators.stuck_fin == p.actuators.stuck_fin);
  DOUBLES_EQUAL(d.current.speed_mps, p.current.speed_mps, 0);
  DOUBLES_EQUAL(d.start_heading_rad, p.start_heading_rad, 1e-15);
  CHECK_EQUAL(d.path.size(), p.path.size());
  DOUBLES_EQUAL(d.path[0].arc.sweep_rad, p.path[0].arc.sweep_rad, 0);
  DOUBLES_EQUAL(d.path[0].arc.start_bearing_rad, p.path[0].arc.start_bearing_rad, 0);
}
