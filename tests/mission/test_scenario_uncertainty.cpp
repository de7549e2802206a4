// The scenario's uncertainty tables: read, refused with file and key, and written back
// exactly (the writer's output loads to the same scenario).
#include <sstream>
#include <string>

#include "host_sim/mission/scenario.hpp"
#include "host_sim/mission/scenario_writer.hpp"

#include <CppUTest/TestHarness.h>

using namespace auv::sim;

namespace {

const char* kBase = R"(
name = "u"
[start]
north_m = 0.0
east_m = 0
depth_m = 3.0
heading_deg = 30.0
[[path]]
type = "line"
from = [0.0, 0.0, 5.0]
to = [100.0, 0.0, 5.0]
[[path]]
type = "arc"
centre_north_m = 100.0
centre_east_m = 20.0
radius_m = 20.0
start_bearing_deg = 270.0
sweep_deg = 180.0
depth_m = 5.0
)";

ScenarioResult load(const std::string& extra) {
  return load_scenario_text(std::string(kBase) + extra, "u.toml");
}

}  // namespace

TEST_GROUP(ScenarioUncertainty){};

TEST(ScenarioUncertainty, TablesAreRead) {
  const ScenarioResult r = load(R"(
[model_error]
added_mass = 1.1
net_buoyancy_n = 200
[navigation]
profile = "mems-grade"
latency_ticks = 2
drop_rate = 0.05
[navigation.bias]
depth_m = 0.03
yaw_deg = 1.0
[actuators]
rudder_offset_deg = 0.5
starboard_thrust = 0.8
stuck_fin = "stern_plane"
stuck_at_s = 50
[current]
speed_mps = 0.2
shear_mps_per_m = -0.01
)");
  CHECK_TRUE_TEXT(r.ok, r.error.c_str());
  const Scenario& s = r.scenario;
  DOUBLES_EQUAL(1.1, s.model_error.added_mass, 0);
  DOUBLES_EQUAL(200, s.model_error.net_buoyancy_n, 0);
  CHECK_EQUAL(std::string("mems-grade"), s.navigation.profile);
  DOUBLES_EQUAL(0.5, s.navigation.white.position_m, 0);
  CHECK_EQUAL(2, s.navigation.latency_ticks);
  DOUBLES_EQUAL(0.03, s.navigation.bias[static_cast<int>(NavChannel::kDepth)], 1e-15);
  DOUBLES_EQUAL(1.0 * M_PI / 180, s.navigation.bias[static_cast<int>(NavChannel::kYaw)], 1e-15);
  DOUBLES_EQUAL(0.8, s.actuators.starboard_thrust, 0);
  CHECK(s.actuators.stuck_fin == FinId::kSternPlane);
  DOUBLES_EQUAL(-0.01, s.current.shear_mps_per_m, 0);
}

TEST(ScenarioUncertainty, MistakesNameTheKey) {
  CHECK(load("[navigation]\nprofile = \"gps\"\n").error.find("u.toml: navigation.profile") == 0);
  CHECK(load("[navigation]\nlatency_ticks = -1\n").error.find("navigation.latency_ticks") !=
        std::string::npos);
  CHECK(load("[navigation.bias]\nfoo_m = 1\n").error.find("navigation.bias.foo_m: unknown") !=
        std::string::npos);
  CHECK(load("[model_error]\nrudder = -1\n").error.find("model_error.rudder: must be a factor") !=
        std::string::npos);
  CHECK(load("[actuators]\nstuck_fin = \"bow\"\n").error.find("actuators.stuck_fin") !=
        std::string::npos);
  CHECK(load("[actuators]\nstopped_propeller = \"centre\"\n")
            .error.find("actuators.stopped_propeller") != std::string::npos);
}

TEST(ScenarioUncertainty, WrittenScenarioLoadsToTheSame) {
  const ScenarioResult r = load(R"(
[model_error]
inertia = 0.87654321
cg_offset_z_m = -0.0042
[navigation]
position_sigma_m = 0.3
drift_m_per_sqrt_s = 0.02
seed = 9
stream = 123
[navigation.bias]
pitch_deg = 0.1
[actuators]
stopped_propeller = "port"
stopped_at_s = 12.5
[current]
speed_mps = 0.25
direction_deg = 33.3
veer_deg_per_m = 0.7
)");
  CHECK_TRUE_TEXT(r.ok, r.error.c_str());
  std::ostringstream os;
  write_scenario_toml(os, r.scenario);
  const ScenarioResult back = load_scenario_text(os.str(), "back.toml");
  CHECK_TRUE_TEXT(back.ok, back.error.c_str());
  const Scenario& a = r.scenario;
  const Scenario& b = back.scenario;
  DOUBLES_EQUAL(a.model_error.inertia, b.model_error.inertia, 0);
  DOUBLES_EQUAL(a.model_error.cg_offset_z_m, b.model_error.cg_offset_z_m, 0);
  CHECK_EQUAL(std::string("custom"), b.navigation.profile);
  DOUBLES_EQUAL(a.navigation.white.position_m, b.navigation.white.position_m, 0);
  DOUBLES_EQUAL(a.navigation.bias[4], b.navigation.bias[4], 1e-18);
  CHECK_EQUAL(a.navigation.stream, b.navigation.stream);
  CHECK(b.actuators.stopped_propeller == PropellerId::kPort);
  DOUBLES_EQUAL(12.5, b.actuators.stopped_at_s, 0);
  DOUBLES_EQUAL(a.current.direction_rad, b.current.direction_rad, 1e-15);
  DOUBLES_EQUAL(a.start_heading_rad, b.start_heading_rad, 1e-15);
  CHECK_EQUAL(2u, b.path.size());
  DOUBLES_EQUAL(a.path[1].arc.sweep_rad, b.path[1].arc.sweep_rad, 0);
  DOUBLES_EQUAL(a.path[1].arc.start_bearing_rad, b.path[1].arc.start_bearing_rad, 0);
  DOUBLES_EQUAL(a.path[0].line.end.north_m, b.path[0].line.end.north_m, 0);
}
