// TOML scenario loading and validation (toml++).
#include "host_sim/mission/scenario.hpp"

#include "host_sim/mission/toml_reader.hpp"

#include <toml++/toml.h>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <sstream>

namespace auv::sim {
namespace {

namespace g = core::guidance;
using TomlReader = toml_reader::Reader;
constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kMaxSegmentGapM = 0.5;  ///< largest accepted gap between consecutive segments

const char* path_error_text(g::PathError e) {
  switch (e) {
    case g::PathError::kOk:
      return "ok";
    case g::PathError::kFull:
      return "too many segments";
    case g::PathError::kZeroLength:
      return "has zero horizontal length";
    case g::PathError::kZeroRadius:
      return "has a radius that is not > 0";
    case g::PathError::kBadSweep:
      return "has a sweep / number of turns that is not > 0";
    case g::PathError::kNotFinite:
      return "has a value that is not finite";
    case g::PathError::kBadDirection:
      return "has a bad direction";
    case g::PathError::kBadKind:
      return "has a bad kind";
  }
  return "is invalid";
}

void read_segment(TomlReader& r, const toml::table& t, std::size_t index, Scenario& s) {
  const std::string prefix = "path[" + std::to_string(index) + "].";
  const std::string type = r.text(t, prefix, "type", "", true);
  g::SegmentResult made;
  if (type == "line") {
    r.known_keys(t, prefix, {"type", "from", "to"});
    made = g::make_line(r.point(t, prefix, "from"), r.point(t, prefix, "to"));
  } else if (type == "arc" || type == "helix") {
    const bool helix = type == "helix";
    if (helix) {
      r.known_keys(t, prefix,
                   {"type", "centre_north_m", "centre_east_m", "radius_m", "start_bearing_deg",
                    "turns", "direction", "start_depth_m", "depth_per_turn_m"});
    } else {
      r.known_keys(t, prefix,
                   {"type", "centre_north_m", "centre_east_m", "radius_m", "start_bearing_deg",
                    "sweep_deg", "direction", "depth_m"});
    }
    const std::string dir = r.text(t, prefix, "direction", "clockwise");
    g::TurnDirection direction = g::TurnDirection::kClockwise;
    if (dir == "counterclockwise" || dir == "counter-clockwise") {
      direction = g::TurnDirection::kCounterClockwise;
    } else if (dir != "clockwise") {
      r.fail(prefix + "direction",
             "must be \"clockwise\" or \"counterclockwise\", not \"" + dir + "\"");
    }
    const auto f = [&](const char* key, double fallback, bool required) {
      return static_cast<float>(r.number(t, prefix, key, fallback, required));
    };
    if (helix) {
      g::HelixSpec h;
      h.centre_north_m = f("centre_north_m", 0, true);
      h.centre_east_m = f("centre_east_m", 0, true);
      h.radius_m = f("radius_m", 0, true);
      h.start_bearing_rad =
          static_cast<float>(kDeg * r.number(t, prefix, "start_bearing_deg", 0, true));
      h.turns = f("turns", 0, true);
      h.direction = direction;
      h.start_depth_m = f("start_depth_m", 0, true);
      h.depth_change_per_turn_m = f("depth_per_turn_m", 0, true);
      made = g::make_helix(h);
    } else {
      g::ArcSpec a;
      a.centre_north_m = f("centre_north_m", 0, true);
      a.centre_east_m = f("centre_east_m", 0, true);
      a.radius_m = f("radius_m", 0, true);
      a.start_bearing_rad =
          static_cast<float>(kDeg * r.number(t, prefix, "start_bearing_deg", 0, true));
      a.sweep_rad = static_cast<float>(kDeg * r.number(t, prefix, "sweep_deg", 0, true));
      a.direction = direction;
      a.depth_m = f("depth_m", 0, true);
      made = g::make_arc(a);
    }
  } else if (!type.empty()) {
    r.fail(prefix + "type", "must be \"line\", \"arc\" or \"helix\", not \"" + type + "\"");
    return;
  }
  if (r.failed())
    return;
  if (made.error != g::PathError::kOk) {
    r.fail(prefix.substr(0, prefix.size() - 1),
           std::string("the segment ") + path_error_text(made.error));
    return;
  }
  s.path.push_back(made.segment);
}

/// [model_error], [navigation] (+ [navigation.bias]) and [actuators]: docs/uncertainty.md.
void read_uncertainty(TomlReader& r, const toml::table& root, Scenario& s) {
  const auto factor = [&r](const toml::table& t, const std::string& prefix, const char* key,
                           double& out) {
    out = r.number(t, prefix, key, out);
    if (!(out >= 0.0 && out <= 10.0))
      r.fail(prefix + key, "must be a factor in [0, 10] (1 = nominal)");
  };
  if (const toml::table* t = root.get_as<toml::table>("model_error")) {
    const std::string p = "model_error.";
    r.known_keys(*t, p,
                 {"added_mass", "inertia", "linear_damping", "cross_flow_drag", "rudder",
                  "stern_plane", "thrust", "net_buoyancy_n", "cg_offset_x_m", "cg_offset_z_m"});
    ModelError& m = s.model_error;
    factor(*t, p, "added_mass", m.added_mass);
    factor(*t, p, "inertia", m.inertia);
    factor(*t, p, "linear_damping", m.linear_damping);
    factor(*t, p, "cross_flow_drag", m.cross_flow_drag);
    factor(*t, p, "rudder", m.rudder);
    factor(*t, p, "stern_plane", m.stern_plane);
    factor(*t, p, "thrust", m.thrust);
    m.net_buoyancy_n = r.number(*t, p, "net_buoyancy_n", 0);
    m.cg_offset_x_m = r.number(*t, p, "cg_offset_x_m", 0);
    m.cg_offset_z_m = r.number(*t, p, "cg_offset_z_m", 0);
    if (std::fabs(m.net_buoyancy_n) > 5000.0)
      r.fail(p + "net_buoyancy_n", "must be within +-5000 N (about 10 % of the weight)");
    if (std::fabs(m.cg_offset_x_m) > 0.5 || std::fabs(m.cg_offset_z_m) > 0.5)
      r.fail(p + "cg_offset", "cg_offset_x_m and cg_offset_z_m must be within +-0.5 m");
  }
  if (const toml::table* t = root.get_as<toml::table>("navigation")) {
    const std::string p = "navigation.";
    r.known_keys(*t, p,
                 {"profile", "position_sigma_m", "depth_sigma_m", "attitude_sigma_deg",
                  "velocity_sigma_mps", "rate_sigma_degps", "drift_m_per_sqrt_s", "latency_ticks",
                  "drop_rate", "max_consecutive_drops", "seed", "stream", "bias"});
    NavigationErrors& n = s.navigation;
    n.profile = r.text(*t, p, "profile", "exact");
    if (!nav_profile_sigmas(n.profile, n.white) && n.profile != "custom")
      r.fail(p + "profile", "must be one of " + std::string(nav_profile_names()) +
                                " or \"custom\", not \"" + n.profile + "\"");
    const auto sigma = [&](const char* key, double& out, double file_to_si) {
      if (t->get(key) == nullptr)
        return;
      out = file_to_si * r.number(*t, p, key, 0);
      if (!(out >= 0.0))
        r.fail(p + key, "must be >= 0");
      n.profile = "custom";
    };
    sigma("position_sigma_m", n.white.position_m, 1.0);
    sigma("depth_sigma_m", n.white.depth_m, 1.0);
    sigma("attitude_sigma_deg", n.white.attitude_rad, kDeg);
    sigma("velocity_sigma_mps", n.white.velocity_mps, 1.0);
    sigma("rate_sigma_degps", n.white.rate_radps, kDeg);
    n.drift_m_per_sqrt_s = r.number(*t, p, "drift_m_per_sqrt_s", 0);
    if (!(n.drift_m_per_sqrt_s >= 0.0))
      r.fail(p + "drift_m_per_sqrt_s", "must be >= 0");
    n.latency_ticks = static_cast<int>(r.integer(*t, p, "latency_ticks", 0, 0, 50));
    n.drop_rate = r.number(*t, p, "drop_rate", 0);
    if (!(n.drop_rate >= 0.0 && n.drop_rate < 1.0))
      r.fail(p + "drop_rate", "must be in [0, 1)");
    n.max_consecutive_drops =
        static_cast<int>(r.integer(*t, p, "max_consecutive_drops", 2, 0, 1000000));
    n.seed = r.seed(*t, p, "seed", 1);
    n.stream = r.seed(*t, p, "stream", 0);
    if (const toml::table* b = t->get_as<toml::table>("bias")) {
      std::vector<const char*> keys;
      for (std::size_t c = 0; c < kNavChannelCount; ++c)
        keys.push_back(nav_channel_key(static_cast<NavChannel>(c)));
      for (const auto& [k, node] : *b) {
        (void)node;
        if (std::find_if(keys.begin(), keys.end(), [&](const char* x) { return k.str() == x; }) ==
            keys.end())
          r.fail(p + "bias." + std::string(k.str()), "unknown channel");
      }
      for (std::size_t c = 0; c < kNavChannelCount; ++c) {
        const auto ch = static_cast<NavChannel>(c);
        n.bias[c] = nav_channel_file_to_si(ch) * r.number(*b, p + "bias.", nav_channel_key(ch), 0);
      }
    } else if (t->get("bias") != nullptr) {
      r.fail(p + "bias", "must be a table ([navigation.bias]) of channel = value");
    }
  }
  if (const toml::table* t = root.get_as<toml::table>("actuators")) {
    const std::string p = "actuators.";
    r.known_keys(*t, p,
                 {"rudder_offset_deg", "stern_offset_deg", "rudder_effectiveness",
                  "stern_effectiveness", "port_thrust", "starboard_thrust", "stuck_fin",
                  "stuck_at_s", "stopped_propeller", "stopped_at_s"});
    ActuatorErrors& a = s.actuators;
    a.rudder_offset_rad = kDeg * r.number(*t, p, "rudder_offset_deg", 0);
    a.stern_offset_rad = kDeg * r.number(*t, p, "stern_offset_deg", 0);
    if (std::fabs(a.rudder_offset_rad) > 10 * kDeg || std::fabs(a.stern_offset_rad) > 10 * kDeg)
      r.fail(p + "offset", "rudder_offset_deg and stern_offset_deg must be within +-10 deg");
    factor(*t, p, "rudder_effectiveness", a.rudder_effectiveness);
    factor(*t, p, "stern_effectiveness", a.stern_effectiveness);
    factor(*t, p, "port_thrust", a.port_thrust);
    factor(*t, p, "starboard_thrust", a.starboard_thrust);
    const std::string fin = r.text(*t, p, "stuck_fin", "none");
    if (!parse_fin(fin, a.stuck_fin))
      r.fail(p + "stuck_fin",
             "must be \"rudder\", \"stern_plane\" or \"none\", not \"" + fin + "\"");
    a.stuck_at_s = r.number(*t, p, "stuck_at_s", 0);
    const std::string prop = r.text(*t, p, "stopped_propeller", "none");
    if (!parse_propeller(prop, a.stopped_propeller))
      r.fail(p + "stopped_propeller",
             "must be \"port\", \"starboard\" or \"none\", not \"" + prop + "\"");
    a.stopped_at_s = r.number(*t, p, "stopped_at_s", 0);
    if (a.stuck_at_s < 0 || a.stopped_at_s < 0)
      r.fail(p + "fault time", "stuck_at_s and stopped_at_s must be >= 0");
  }
}

}  // namespace

namespace {

void read_supervision(TomlReader& r, const toml::table& root, node::MonitorLimits& l) {
  const toml::table* t = root.get_as<toml::table>("supervision");
  if (t == nullptr) {
    return;
  }
  const std::string p = "supervision.";
  r.known_keys(*t, p,
               {"arm_tracking_after_s", "cross_track_limit_m", "cross_track_time_s",
                "progress_window_s", "progress_min_m", "max_depth_m", "box_north_m", "box_east_m",
                "max_roll_deg", "max_pitch_deg", "mission_time_s", "navigation_lost_time_s"});
  const auto number = [&](const char* key, float fallback) {
    return static_cast<float>(r.number(*t, p, key, fallback));
  };
  constexpr double kRadPerDeg = 3.14159265358979323846 / 180.0;
  l.arm_tracking_after_s = number("arm_tracking_after_s", l.arm_tracking_after_s);
  l.cross_track_limit_m = number("cross_track_limit_m", l.cross_track_limit_m);
  l.cross_track_time_s = number("cross_track_time_s", l.cross_track_time_s);
  l.progress_window_s = number("progress_window_s", l.progress_window_s);
  l.progress_min_m = number("progress_min_m", l.progress_min_m);
  l.max_depth_m = number("max_depth_m", l.max_depth_m);
  l.max_roll_rad =
      static_cast<float>(r.number(*t, p, "max_roll_deg", l.max_roll_rad / kRadPerDeg) * kRadPerDeg);
  l.max_pitch_rad = static_cast<float>(
      r.number(*t, p, "max_pitch_deg", l.max_pitch_rad / kRadPerDeg) * kRadPerDeg);
  l.mission_time_s = number("mission_time_s", l.mission_time_s);
  l.navigation_lost_time_s = number("navigation_lost_time_s", l.navigation_lost_time_s);
  double low = l.box_north_min_m, high = l.box_north_max_m;
  r.range(*t, p, "box_north_m", low, high);
  l.box_north_min_m = static_cast<float>(low);
  l.box_north_max_m = static_cast<float>(high);
  low = l.box_east_min_m, high = l.box_east_max_m;
  r.range(*t, p, "box_east_m", low, high);
  l.box_east_min_m = static_cast<float>(low);
  l.box_east_max_m = static_cast<float>(high);
  const std::string problem = node::validate(l);
  if (!problem.empty()) {
    r.fail("supervision", problem);
  }
}

ScenarioResult read_scenario(const toml::table& root, const std::string& path) {
  ScenarioResult result;
  TomlReader r(path);
  Scenario& s = result.scenario;
  s.source = path;
  r.known_keys(root, "",
               {"name", "description", "start", "mission", "current", "guidance", "path",
                "model_error", "navigation", "actuators", "supervision"});
  s.name = r.text(root, "", "name", "", true);
  s.description = r.text(root, "", "description", "");

  if (const toml::table* t = root.get_as<toml::table>("start")) {
    r.known_keys(*t, "start.", {"north_m", "east_m", "depth_m", "heading_deg", "surge_mps"});
    s.start_north_m = r.number(*t, "start.", "north_m", 0, true);
    s.start_east_m = r.number(*t, "start.", "east_m", 0, true);
    s.start_depth_m = r.number(*t, "start.", "depth_m", 0, true);
    s.start_heading_rad = kDeg * r.number(*t, "start.", "heading_deg", 0, true);
    s.start_surge_mps = r.number(*t, "start.", "surge_mps", 0);
    if (s.start_depth_m < 0)
      r.fail("start.depth_m", "must be >= 0 (depth is positive down)");
  } else {
    r.fail("start", "missing table [start] (north_m, east_m, depth_m, heading_deg)");
  }
  if (const toml::table* t = root.get_as<toml::table>("mission")) {
    r.known_keys(
        *t, "mission.",
        {"surge_mps", "duration_s", "steady_from_s", "settle_after_switch_s", "propeller"});
    s.surge_ref_mps = r.number(*t, "mission.", "surge_mps", 1.8);
    s.duration_s = r.number(*t, "mission.", "duration_s", 600.0);
    s.steady_from_s = r.number(*t, "mission.", "steady_from_s", 120.0);
    s.settle_after_switch_s = r.number(*t, "mission.", "settle_after_switch_s", 0.0);
    if (!(s.settle_after_switch_s >= 0 && std::isfinite(s.settle_after_switch_s)))
      r.fail("mission.settle_after_switch_s", "must be >= 0 [s]");
    s.propeller = r.text(*t, "mission.", "propeller", "paper");
    if (!(s.surge_ref_mps > 0 && s.surge_ref_mps <= 3.0))
      r.fail("mission.surge_mps", "must be in (0, 3] m/s");
    if (!(s.duration_s > 0))
      r.fail("mission.duration_s", "must be > 0");
    if (!(s.steady_from_s >= 0 && s.steady_from_s < s.duration_s))
      r.fail("mission.steady_from_s", "must be in [0, duration_s)");
    if (s.propeller != "paper" && s.propeller != "stock")
      r.fail("mission.propeller", "must be \"paper\" (2450 rpm) or \"stock\" (1500 rpm)");
  }
  if (const toml::table* t = root.get_as<toml::table>("current")) {
    r.known_keys(*t, "current.",
                 {"speed_mps", "direction_deg", "vertical_mps", "varying", "time_constant_s",
                  "speed_sigma_mps", "direction_sigma_deg", "max_speed_mps", "seed",
                  "shear_mps_per_m", "veer_deg_per_m"});
    CurrentConfig& c = s.current;
    c.speed_mps = r.number(*t, "current.", "speed_mps", 0);
    c.direction_rad = kDeg * r.number(*t, "current.", "direction_deg", 0);
    c.vertical_mps = r.number(*t, "current.", "vertical_mps", 0);
    c.varying = r.boolean(*t, "current.", "varying", false);
    c.speed_time_constant_s = c.direction_time_constant_s =
        r.number(*t, "current.", "time_constant_s", 300);
    c.speed_sigma_mps = r.number(*t, "current.", "speed_sigma_mps", 0.05);
    c.direction_sigma_rad = kDeg * r.number(*t, "current.", "direction_sigma_deg", 10);
    c.max_speed_mps = r.number(*t, "current.", "max_speed_mps", std::max(1.0, 2.0 * c.speed_mps));
    c.seed = r.seed(*t, "current.", "seed", 1);
    c.shear_mps_per_m = r.number(*t, "current.", "shear_mps_per_m", 0);
    c.veer_rad_per_m = kDeg * r.number(*t, "current.", "veer_deg_per_m", 0);
    if (c.speed_mps < 0)
      r.fail("current.speed_mps", "must be >= 0");
    if (c.speed_sigma_mps < 0)
      r.fail("current.speed_sigma_mps", "must be >= 0");
    if (c.direction_sigma_rad < 0)
      r.fail("current.direction_sigma_deg", "must be >= 0");
    if (c.varying && !(c.max_speed_mps >= c.speed_mps))
      r.fail("current.max_speed_mps", "must be >= current.speed_mps");
    if (!(c.speed_time_constant_s > 0))
      r.fail("current.time_constant_s", "must be > 0");
  }
  if (const toml::table* t = root.get_as<toml::table>("guidance")) {
    r.known_keys(*t, "guidance.",
                 {"lookahead_factor", "law", "ilos", "corner_radius_m", "turn_preview_s"});
    s.lookahead_factor = r.number(*t, "guidance.", "lookahead_factor", 2.0);
    s.corner_radius_m = r.number(*t, "guidance.", "corner_radius_m", 0.0);
    s.turn_preview_s = r.number(*t, "guidance.", "turn_preview_s", s.turn_preview_s);
    if (!(s.corner_radius_m == 0.0 || (s.corner_radius_m >= 10.0 && s.corner_radius_m <= 200.0)))
      r.fail("guidance.corner_radius_m", "must be 0 (corners not rounded) or in [10, 200] m");
    if (!(s.turn_preview_s >= 0.0 && s.turn_preview_s <= 10.0))
      r.fail("guidance.turn_preview_s", "must be in [0, 10] s");
    // `ilos = true` is the older spelling of law = "ilos"; both may be given if they agree.
    const bool ilos = r.boolean(*t, "guidance.", "ilos", false);
    const std::string law = r.text(*t, "guidance.", "law", ilos ? "ilos" : "los");
    if (!parse_guidance_law(law, s.guidance_law))
      r.fail("guidance.law",
             "must be \"los\" (LOS, crab measured over ground), \"ilos\" "
             "(integral LOS) or \"alos\" (adaptive LOS), not \"" +
                 law + "\"");
    else if (ilos && s.guidance_law != g::GuidanceLaw::kIlos)
      r.fail("guidance.ilos", "is true, but guidance.law is \"" + law + "\"");
    if (s.lookahead_factor < 2.0 || s.lookahead_factor > 5.0)
      r.fail("guidance.lookahead_factor", "must be in [2, 5] (Delta = n L, paper eq. 44)");
  }
  read_supervision(r, root, s.supervision);
  read_uncertainty(r, root, s);
  if (const toml::array* arr = root.get_as<toml::array>("path")) {
    std::size_t index = 0;
    for (const toml::node& n : *arr) {
      if (const toml::table* seg = n.as_table()) {
        read_segment(r, *seg, index, s);
      } else {
        r.fail("path[" + std::to_string(index) + "]", "must be a table ([[path]])");
      }
      ++index;
    }
    if (arr->empty())
      r.fail("path", "must have at least one segment");
    // Consecutive segments must join: a gap makes the tracker jump (and is always a typo,
    // e.g. an arc's start bearing measured from the wrong axis).
    for (std::size_t i = 1; i < s.path.size() && !r.failed(); ++i) {
      const g::NedPoint end = g::segment_end(s.path[i - 1]);
      const g::NedPoint start = g::segment_start(s.path[i]);
      const double gap =
          std::hypot(std::hypot(start.north_m - end.north_m, start.east_m - end.east_m),
                     start.down_m - end.down_m);
      if (gap > kMaxSegmentGapM) {
        std::ostringstream what;
        what.precision(4);
        what << "starts at (" << start.north_m << ", " << start.east_m << ", " << start.down_m
             << "), " << gap << " m from the end of path[" << i - 1 << "] at (" << end.north_m
             << ", " << end.east_m << ", " << end.down_m << "); consecutive segments must join";
        r.fail("path[" + std::to_string(i) + "]", what.str());
      }
    }
    if (s.path.size() > core::guidance::kMaxPathSegments)
      r.fail("path",
             "has more than " + std::to_string(core::guidance::kMaxPathSegments) + " segments");
  } else if (root.get("path") != nullptr) {
    r.fail("path", "must be an array of tables: write [[path]] (two brackets) for each segment");
  } else {
    r.fail("path",
           "missing: give the path as [[path]] tables (type = \"line\" | \"arc\" | \"helix\")");
  }
  if (r.failed()) {
    result.error = r.error();
    return result;
  }
  result.ok = true;
  return result;
}

}  // namespace

ScenarioResult load_scenario_file(const std::string& path) {
  toml::table root;
  std::string error;
  if (!toml_reader::parse_file(path, root, error))
    return {false, error, {}};
  return read_scenario(root, path);
}

const char* guidance_law_name(core::guidance::GuidanceLaw law) {
  switch (law) {
    case core::guidance::GuidanceLaw::kIlos:
      return "ilos";
    case core::guidance::GuidanceLaw::kAlos:
      return "alos";
    case core::guidance::GuidanceLaw::kLos:
      break;
  }
  return "los";
}

bool parse_guidance_law(const std::string& name, core::guidance::GuidanceLaw& law) {
  for (const auto candidate :
       {core::guidance::GuidanceLaw::kLos, core::guidance::GuidanceLaw::kIlos,
        core::guidance::GuidanceLaw::kAlos}) {
    if (name == guidance_law_name(candidate)) {
      law = candidate;
      return true;
    }
  }
  return false;
}

ScenarioResult load_scenario_text(const std::string& text, const std::string& source_name) {
  toml::table root;
  try {
    root = toml::parse(text, source_name);
  } catch (const toml::parse_error& e) {
    std::ostringstream msg;
    msg << source_name << ":" << e.source().begin.line << ":" << e.source().begin.column << ": "
        << e.description();
    return {false, msg.str(), {}};
  }
  return read_scenario(root, source_name);
}

ScenarioResult load_scenario(const std::string& name_or_file, const std::string& scenario_dir) {
  namespace fs = std::filesystem;
  if (name_or_file.find('/') != std::string::npos || name_or_file.ends_with(".toml")) {
    if (!fs::exists(name_or_file)) {
      return {false, name_or_file + ": no such scenario file", {}};
    }
    return load_scenario_file(name_or_file);
  }
  const fs::path file = fs::path(scenario_dir) / (name_or_file + ".toml");
  if (!fs::exists(file)) {
    std::string known;
    if (fs::is_directory(scenario_dir)) {
      for (const auto& e : fs::directory_iterator(scenario_dir)) {
        if (e.path().extension() == ".toml")
          known += " " + e.path().stem().string();
      }
    }
    return {false, "unknown scenario '" + name_or_file + "' (known:" + known + ")", {}};
  }
  return load_scenario_file(file.string());
}

}  // namespace auv::sim
