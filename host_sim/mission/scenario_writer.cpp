// Scenario TOML writer: the keys scenario.cpp reads, in the same units.
#include "host_sim/mission/scenario_writer.hpp"

#include <cstdio>
#include <numbers>
#include <string>

namespace auv::sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

std::string num(double x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  std::string s = buf;
  // TOML needs a float to look like one only where a float is required; the reader takes
  // integers for numbers, so "3" is fine.
  return s;
}

std::string num_f(float x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.9g", static_cast<double>(x));
  return buf;
}

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (c == '\n') {
      out += "\\n";
    } else {
      out += c;
    }
  }
  return out + "\"";
}

}  // namespace

void write_scenario_toml(std::ostream& os, const Scenario& s) {
  namespace g = core::guidance;
  os << "name = " << quoted(s.name) << "\n";
  os << "description = " << quoted(s.description) << "\n\n";
  os << "[start]\nnorth_m = " << num(s.start_north_m) << "\neast_m = " << num(s.start_east_m)
     << "\ndepth_m = " << num(s.start_depth_m)
     << "\nheading_deg = " << num(s.start_heading_rad / kDeg)
     << "\nsurge_mps = " << num(s.start_surge_mps) << "\n\n";
  os << "[mission]\nsurge_mps = " << num(s.surge_ref_mps) << "\nduration_s = " << num(s.duration_s)
     << "\nsteady_from_s = " << num(s.steady_from_s)
     << "\nsettle_after_switch_s = " << num(s.settle_after_switch_s)
     << "\npropeller = " << quoted(s.propeller) << "\n\n";
  const CurrentConfig& c = s.current;
  os << "[current]\nspeed_mps = " << num(c.speed_mps)
     << "\ndirection_deg = " << num(c.direction_rad / kDeg)
     << "\nvertical_mps = " << num(c.vertical_mps)
     << "\nshear_mps_per_m = " << num(c.shear_mps_per_m)
     << "\nveer_deg_per_m = " << num(c.veer_rad_per_m / kDeg)
     << "\nvarying = " << (c.varying ? "true" : "false")
     << "\ntime_constant_s = " << num(c.speed_time_constant_s)
     << "\nspeed_sigma_mps = " << num(c.speed_sigma_mps)
     << "\ndirection_sigma_deg = " << num(c.direction_sigma_rad / kDeg)
     << "\nmax_speed_mps = " << num(c.max_speed_mps) << "\nseed = " << c.seed << "\n\n";
  os << "[guidance]\nlookahead_factor = " << num(s.lookahead_factor) << "\nlaw = \""
     << guidance_law_name(s.guidance_law) << "\"\ncorner_radius_m = " << num(s.corner_radius_m)
     << "\nturn_preview_s = " << num(s.turn_preview_s) << "\n\n";
  const node::MonitorLimits& l = s.supervision;
  os << "[supervision]\narm_tracking_after_s = " << num(l.arm_tracking_after_s)
     << "\ncross_track_limit_m = " << num(l.cross_track_limit_m)
     << "\ncross_track_time_s = " << num(l.cross_track_time_s)
     << "\nprogress_window_s = " << num(l.progress_window_s)
     << "\nprogress_min_m = " << num(l.progress_min_m) << "\nmax_depth_m = " << num(l.max_depth_m)
     << "\nbox_north_m = [" << num(l.box_north_min_m) << ", " << num(l.box_north_max_m) << "]"
     << "\nbox_east_m = [" << num(l.box_east_min_m) << ", " << num(l.box_east_max_m) << "]"
     << "\nmax_roll_deg = " << num(l.max_roll_rad / kDeg)
     << "\nmax_pitch_deg = " << num(l.max_pitch_rad / kDeg)
     << "\nmission_time_s = " << num(l.mission_time_s)
     << "\nnavigation_lost_time_s = " << num(l.navigation_lost_time_s) << "\n\n";

  const ModelError& m = s.model_error;
  os << "[model_error]\nadded_mass = " << num(m.added_mass) << "\ninertia = " << num(m.inertia)
     << "\nlinear_damping = " << num(m.linear_damping)
     << "\ncross_flow_drag = " << num(m.cross_flow_drag) << "\nrudder = " << num(m.rudder)
     << "\nstern_plane = " << num(m.stern_plane) << "\nthrust = " << num(m.thrust)
     << "\nnet_buoyancy_n = " << num(m.net_buoyancy_n)
     << "\ncg_offset_x_m = " << num(m.cg_offset_x_m) << "\ncg_offset_z_m = " << num(m.cg_offset_z_m)
     << "\n\n";

  const NavigationErrors& n = s.navigation;
  NavGroupSigmas profile;
  const bool named = nav_profile_sigmas(n.profile, profile);
  os << "[navigation]\nprofile = " << quoted(named ? n.profile : "custom") << "\n";
  if (!named) {
    os << "position_sigma_m = " << num(n.white.position_m)
       << "\ndepth_sigma_m = " << num(n.white.depth_m)
       << "\nattitude_sigma_deg = " << num(n.white.attitude_rad / kDeg)
       << "\nvelocity_sigma_mps = " << num(n.white.velocity_mps)
       << "\nrate_sigma_degps = " << num(n.white.rate_radps / kDeg) << "\n";
  }
  os << "drift_m_per_sqrt_s = " << num(n.drift_m_per_sqrt_s)
     << "\nlatency_ticks = " << n.latency_ticks << "\ndrop_rate = " << num(n.drop_rate)
     << "\nmax_consecutive_drops = " << n.max_consecutive_drops << "\nseed = " << n.seed
     << "\nstream = " << n.stream << "\n\n[navigation.bias]\n";
  for (std::size_t i = 0; i < kNavChannelCount; ++i) {
    const auto ch = static_cast<NavChannel>(i);
    os << nav_channel_key(ch) << " = " << num(n.bias[i] / nav_channel_file_to_si(ch)) << "\n";
  }
  os << "\n";

  const ActuatorErrors& a = s.actuators;
  os << "[actuators]\nrudder_offset_deg = " << num(a.rudder_offset_rad / kDeg)
     << "\nstern_offset_deg = " << num(a.stern_offset_rad / kDeg)
     << "\nrudder_effectiveness = " << num(a.rudder_effectiveness)
     << "\nstern_effectiveness = " << num(a.stern_effectiveness)
     << "\nport_thrust = " << num(a.port_thrust)
     << "\nstarboard_thrust = " << num(a.starboard_thrust)
     << "\nstuck_fin = " << quoted(fin_name(a.stuck_fin)) << "\nstuck_at_s = " << num(a.stuck_at_s)
     << "\nstopped_propeller = " << quoted(propeller_name(a.stopped_propeller))
     << "\nstopped_at_s = " << num(a.stopped_at_s) << "\n";

  for (const g::PathSegment& p : s.path) {
    os << "\n[[path]]\n";
    if (p.kind == g::SegmentKind::kLine) {
      os << "type = \"line\"\nfrom = [" << num_f(p.line.start.north_m) << ", "
         << num_f(p.line.start.east_m) << ", " << num_f(p.line.start.down_m) << "]\nto = ["
         << num_f(p.line.end.north_m) << ", " << num_f(p.line.end.east_m) << ", "
         << num_f(p.line.end.down_m) << "]\n";
      continue;
    }
    const g::ArcGeometry& arc = p.arc;
    const bool helix = arc.depth_change_per_turn_m != 0.0f;
    os << "type = " << (helix ? "\"helix\"" : "\"arc\"")
       << "\ncentre_north_m = " << num_f(arc.centre_north_m)
       << "\ncentre_east_m = " << num_f(arc.centre_east_m) << "\nradius_m = " << num_f(arc.radius_m)
       << "\nstart_bearing_deg = " << num(static_cast<double>(arc.start_bearing_rad) / kDeg)
       << "\ndirection = "
       << (arc.direction == g::TurnDirection::kClockwise ? "\"clockwise\"" : "\"counterclockwise\"")
       << "\n";
    if (helix) {
      os << "turns = " << num(static_cast<double>(arc.sweep_rad) / (2.0 * std::numbers::pi))
         << "\nstart_depth_m = " << num_f(arc.start_depth_m)
         << "\ndepth_per_turn_m = " << num_f(arc.depth_change_per_turn_m) << "\n";
    } else {
      os << "sweep_deg = " << num(static_cast<double>(arc.sweep_rad) / kDeg)
         << "\ndepth_m = " << num_f(arc.start_depth_m) << "\n";
    }
  }
}

}  // namespace auv::sim
