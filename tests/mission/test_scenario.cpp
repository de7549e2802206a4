// Scenario files: the shipped paper mission, and mistakes reported with file and key.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include "host_sim/mission/scenario.hpp"

// CppUTest last: its leak-detection macros redefine new.
#include <CppUTest/TestHarness.h>

using namespace auv::sim;

namespace {

const char* kGood = R"(
name = "t"
[start]
north_m = 1.0
east_m = 2
depth_m = 3.0
heading_deg = 45.0
[[path]]
type = "line"
from = [0.0, 0.0, 5.0]
to = [100.0, 0.0, 5.0]
)";

std::string write_temp(const std::string& text) {
  static int counter = 0;
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("auv_scenario_test_" + std::to_string(counter++) + ".toml"))
                               .string();
  std::ofstream(path) << text;
  return path;
}

ScenarioResult load_text(const std::string& text) {
  const std::string path = write_temp(text);
  ScenarioResult r = load_scenario_file(path);
  std::remove(path.c_str());
  return r;
}

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  if (at != std::string::npos)
    s.replace(at, from.size(), to);
  return s;
}

bool contains(const std::string& s, const char* part) {
  return s.find(part) != std::string::npos;
}

}  // namespace

TEST_GROUP(Scenario){};

TEST(Scenario, PaperSpiralShipsWithThePapersNumbers) {
  const ScenarioResult r = load_scenario("paper-spiral", AUV_SCENARIO_DIR);
  CHECK_TRUE(r.ok);
  const Scenario& s = r.scenario;
  DOUBLES_EQUAL(0.0, s.start_north_m, 0.0);
  DOUBLES_EQUAL(35.0, s.start_east_m, 0.0);
  DOUBLES_EQUAL(0.5, s.start_depth_m, 0.0);
  DOUBLES_EQUAL(std::numbers::pi / 2.0, s.start_heading_rad, 1e-12);
  DOUBLES_EQUAL(1.8, s.surge_ref_mps, 0.0);
  LONGS_EQUAL(1, static_cast<long>(s.path.size()));
  const auto& arc = s.path[0].arc;
  DOUBLES_EQUAL(30.0, arc.radius_m, 1e-6);
  DOUBLES_EQUAL(3.0 * 2.0 * std::numbers::pi, arc.sweep_rad, 1e-5);
  DOUBLES_EQUAL(10.0, arc.depth_change_per_turn_m, 1e-6);
  CHECK(arc.direction == auv::core::guidance::TurnDirection::kClockwise);
}

TEST(Scenario, AGoodUserFileLoads) {
  const ScenarioResult r = load_text(kGood);
  CHECK_TRUE(r.ok);
  DOUBLES_EQUAL(2.0, r.scenario.start_east_m, 0.0);  // an integer is a number too
  DOUBLES_EQUAL(0.0, r.scenario.current.speed_mps, 0.0);
}

TEST(Scenario, UnknownNameListsTheKnownOnes) {
  const ScenarioResult r = load_scenario("no-such-mission", AUV_SCENARIO_DIR);
  CHECK_FALSE(r.ok);
  CHECK(contains(r.error, "no-such-mission"));
  CHECK(contains(r.error, "paper-spiral"));
}

TEST(Scenario, MistakesNameTheFileTheKeyAndTheProblem) {
  struct Case {
    std::string text;
    const char* key;
    const char* what;
  };
  const Case cases[] = {
      {replace(kGood, "heading_deg = 45.0", ""), "start.heading_deg", "missing"},
      {replace(kGood, "depth_m = 3.0", "depth_m = \"deep\""), "start.depth_m", "must be a number"},
      {replace(kGood, "depth_m = 3.0", "depth_m = -3.0"), "start.depth_m", ">= 0"},
      {replace(kGood, "name = \"t\"", "name = \"t\"\nspeed = 2"), "speed", "unknown key"},
      {replace(kGood, "type = \"line\"", "type = \"spline\""), "path[0].type", "\"line\""},
      {replace(kGood, "to = [100.0, 0.0, 5.0]", "to = [100.0, 0.0]"), "path[0].to",
       "three numbers"},
      {replace(kGood, "to = [100.0, 0.0, 5.0]", "to = [0.0, 0.0, 9.0]"), "path[0]",
       "zero horizontal length"},
      {std::string(kGood) + "[guidance]\nlookahead_factor = 7\n", "guidance.lookahead_factor",
       "[2, 5]"},
      {std::string(kGood) + "[current]\nspeed_mps = -1\n", "current.speed_mps", ">= 0"},
      {std::string(kGood) + "[[path]]\ntype = \"arc\"\ncentre_north_m = 0\ncentre_east_m = 0\n"
                            "radius_m = 0\nstart_bearing_deg = 0\nsweep_deg = 90\ndepth_m = 5\n",
       "path[1]", "radius"},
      {replace(kGood, "[[path]]\ntype = \"line\"\nfrom = [0.0, 0.0, 5.0]\nto = [100.0, 0.0, 5.0]",
               ""),
       "path", "missing"},
  };
  for (const Case& c : cases) {
    const std::string path = write_temp(c.text);
    const ScenarioResult r = load_scenario_file(path);
    std::remove(path.c_str());
    CHECK_FALSE(r.ok);
    if (!contains(r.error, path.c_str()) || !contains(r.error, c.key) ||
        !contains(r.error, c.what)) {
      FAIL(("unexpected message: " + r.error + " (wanted key " + c.key + ", '" + c.what + "')")
               .c_str());
    }
  }
}

TEST(Scenario, SegmentsThatDoNotJoinAreRefused) {
  // A 25 m half circle whose start bearing is 180 deg (south of the centre) instead of
  // 270 deg (west): it starts 25 sqrt(2) = 35.36 m from the end of the line.
  const std::string text = std::string(kGood) +
                           "[[path]]\ntype = \"arc\"\ncentre_north_m = 100\ncentre_east_m = 25\n"
                           "radius_m = 25\nstart_bearing_deg = 180\nsweep_deg = 180\ndepth_m = 5\n";
  const ScenarioResult r = load_text(text);
  CHECK_FALSE(r.ok);
  CHECK(contains(r.error, "path[1]"));
  CHECK(contains(r.error, "35.36 m"));
  const ScenarioResult fixed =
      load_text(replace(text, "start_bearing_deg = 180", "start_bearing_deg = 270"));
  CHECK_TRUE(fixed.ok);
}

TEST(Scenario, LawnmowerShipsAndJoinsUp) {
  const ScenarioResult r = load_scenario("lawnmower", AUV_SCENARIO_DIR);
  CHECK_TRUE(r.ok);
  LONGS_EQUAL(5, static_cast<long>(r.scenario.path.size()));
}

TEST(Scenario, SyntaxErrorsGiveTheLine) {
  const ScenarioResult r = load_text("name = \"x\"\n[start\nnorth_m = 1\n");
  CHECK_FALSE(r.ok);
  CHECK(contains(r.error, ":2:"));
}
