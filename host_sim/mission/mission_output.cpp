// Mission output: CSV rows, path samples, JSON summary, plots.
#include "host_sim/mission/mission_output.hpp"

#include "host_sim/io/run_program.hpp"
#include "host_sim/mission/world_json.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <vector>

namespace auv::sim {

int time_decimals(double period_s) {
  int decimals = 0;
  double scaled = period_s;
  while (decimals < 6 && std::fabs(scaled - std::round(scaled)) > 1e-9) {
    scaled *= 10.0;
    ++decimals;
  }
  return decimals;
}

const char* log_header() {
  return "t,x,y,z,phi,theta,psi,u,v,w,p,q,r,u_rel,current_n,current_e,"
         "chi_d,psi_d,psi_ref,z_d,u_d,e_y,e_z,e_u,e_psi,progress,"
         "cmd_rpm_port,cmd_rpm_stbd,cmd_rudder,cmd_stern,delta_r,delta_s,n_port,n_stbd,"
         "thrust,w_speed,w_dive1,w_dive2,w_steer,b_hat,theta_cmd,"
         "sat_rudder,sat_stern,sat_thrust,complete,surfaced,"
         "truth_e_y,truth_e_z,truth_progress,nav_x,nav_y,nav_z,nav_psi,nav_sent\n";
}

void write_log_row(std::ostream& os, const MissionTick& k, int time_decimals) {
  const PlantState& s = k.truth;
  const auto& t = k.autopilot.telemetry;
  const auto& c = k.autopilot.command;
  char time_txt[32];  // as many decimals as the period needs
  std::snprintf(time_txt, sizeof time_txt, "%.*f", time_decimals, k.time_s);
  char line[1600];
  std::snprintf(
      line, sizeof line,
      "%s,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,"
      "%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,"
      "%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,"
      "%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,"
      "%d,%d,%d,%d,%d,"
      "%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%d\n",
      time_txt, s.eta(0), s.eta(1), s.eta(2), s.eta(3), s.eta(4), s.eta(5), s.nu(0), s.nu(1),
      s.nu(2), s.nu(3), s.nu(4), s.nu(5), k.surge_rel_mps, k.current_ned(0), k.current_ned(1),
      double(t.course_desired_rad), double(t.heading_desired_rad), double(t.heading_ref_rad),
      double(t.depth_desired_m), double(t.surge_ref_mps), double(t.cross_track_m),
      double(t.vertical_track_m), double(t.speed_error_mps), double(t.heading_error_rad),
      double(t.progress_m), double(c.rpm_port), double(c.rpm_stbd), double(c.rudder_rad),
      double(c.stern_rad), s.act.rudder_rad, s.act.stern_rad, s.act.rpm_port, s.act.rpm_stbd,
      double(t.thrust_n), double(t.speed_weight_norm), double(t.diving_w1_norm),
      double(t.diving_w2_norm), double(t.steering_weight_norm), double(t.steering_b_hat),
      double(t.pitch_command_rad), t.rudder_saturated, t.stern_saturated, t.thrust_saturated,
      t.complete, k.surfaced, k.track.cross_track_m, k.track.depth_error_m, k.track.progress_m,
      // Mission coordinates: the navigation's origin added back.
      double(k.nav.north_m) + k.nav_origin.north_km * 1000.0,
      double(k.nav.east_m) + k.nav_origin.east_km * 1000.0, double(k.nav.depth_m),
      double(k.nav.yaw_rad), k.nav_sent ? 1 : 0);
  os << line;
}

const char* node_log_header() {
  return "t,nav_sent,mode,fault_bits,cycle_time_us,max_cycle_time_us,overruns\n";
}

void write_node_row(std::ostream& os, const MissionTick& k, int time_decimals) {
  char line[128];
  std::snprintf(line, sizeof line, "%.*f,%d,%u,%u,%u,%u,%u\n", time_decimals, k.time_s,
                k.nav_sent ? 1 : 0, static_cast<unsigned>(k.node.mode),
                static_cast<unsigned>(k.node.fault_bits), k.node.cycle_time_us,
                k.node.max_cycle_time_us, k.node.overruns);
  os << line;
}

std::string failsafe_report(const MissionOptions& o, const MissionResult& r) {
  char line[256];
  if (r.failsafe_at_s < 0.0) {
    std::snprintf(line, sizeof line, "navigation cut at %.1f s for %.1f s: NO failsafe",
                  o.nav_cut_at_s, o.nav_cut_for_s);
    return line;
  }
  char resumed[96] = "never RUN again";
  if (r.resumed_at_s >= 0.0)
    std::snprintf(resumed, sizeof resumed, "RUN command at %.1f s, RUN again at %.1f s",
                  r.run_command_at_s, r.resumed_at_s);
  std::snprintf(line, sizeof line,
                "navigation cut at %.1f s for %.1f s: failsafe at %.1f s (%.1f s after the last "
                "navigation at %.1f s), %s",
                o.nav_cut_at_s, o.nav_cut_for_s, r.failsafe_at_s,
                r.failsafe_at_s - r.last_nav_before_failsafe_s, r.last_nav_before_failsafe_s,
                resumed);
  return line;
}

void write_path_samples(std::ostream& os, const std::vector<core::guidance::PathSegment>& path,
                        double step_m) {
  namespace g = core::guidance;
  os << "x,y,z\n";
  for (const g::PathSegment& seg : path) {
    const double length = g::segment_length_m(seg);
    const int n = std::max(2, static_cast<int>(std::ceil(length / step_m)) + 1);
    for (int i = 0; i < n; ++i) {
      const double f = static_cast<double>(i) / (n - 1);
      double x, y, z;
      if (seg.kind == g::SegmentKind::kLine) {
        const auto& a = seg.line.start;
        const auto& b = seg.line.end;
        x = a.north_m + f * (b.north_m - a.north_m);
        y = a.east_m + f * (b.east_m - a.east_m);
        z = a.down_m + f * (b.down_m - a.down_m);
      } else {
        const auto& a = seg.arc;
        const double sign = a.direction == g::TurnDirection::kClockwise ? 1.0 : -1.0;
        const double bearing = a.start_bearing_rad + sign * f * a.sweep_rad;
        x = a.centre_north_m + a.radius_m * std::cos(bearing);
        y = a.centre_east_m + a.radius_m * std::sin(bearing);
        z = a.start_depth_m + a.depth_change_per_turn_m * f * a.sweep_rad / (2.0 * M_PI);
      }
      char line[96];
      std::snprintf(line, sizeof line, "%.4f,%.4f,%.4f\n", x, y, z);
      os << line;
    }
  }
}

namespace {
// An empty window (a run shorter than steady_from_s) has no metrics: null, not a
// perfect-looking 0.
nlohmann::ordered_json metrics_json(const ErrorMetrics& m) {
  nlohmann::ordered_json j;
  j["samples"] = m.samples;
  if (m.samples == 0) {
    for (const char* key : {"cross_track_rms_m", "cross_track_max_m", "cross_track_p2p_m",
                            "depth_rms_m", "depth_max_m", "speed_rms_mps", "speed_max_mps",
                            "rudder_saturated_fraction", "stern_saturated_fraction"}) {
      j[key] = nullptr;
    }
    return j;
  }
  j["cross_track_rms_m"] = m.cross_track_rms_m;
  j["cross_track_max_m"] = m.cross_track_max_m;
  j["cross_track_p2p_m"] = m.cross_track_p2p_m;
  j["depth_rms_m"] = m.depth_rms_m;
  j["depth_max_m"] = m.depth_max_m;
  j["speed_rms_mps"] = m.speed_rms_mps;
  j["speed_max_mps"] = m.speed_max_mps;
  j["rudder_saturated_fraction"] = m.rudder_saturated_fraction;
  j["stern_saturated_fraction"] = m.stern_saturated_fraction;
  return j;
}
}  // namespace

void write_summary_json(std::ostream& os, const RunSummary& s) {
  nlohmann::ordered_json j;
  j["scenario"] = s.scenario;
  j["controller"] = s.controller;
  j["gains"] = s.gains;
  j["guidance"] = s.guidance;
  j["core"] = s.core;
  j["core_source"] = s.core_source;
  j["current_mps"] = s.current_mps;
  j["current_dir_deg"] = s.current_dir_deg;
  // Times are whole ticks: print them as such (k * 0.1 accumulates representation error).
  const double per_s = std::pow(10.0, time_decimals(s.period_s));
  const auto tick_time = [per_s](double t_s) { return std::round(t_s * per_s) / per_s; };
  j["duration_s"] = tick_time(s.result.end_time_s);
  j["max_duration_s"] = s.duration_s;
  j["completed"] = s.result.completed;
  if (!s.result.error.empty())
    j["error"] = s.result.error;  // the run broke off: non-finite, or diverged
  j["node_completed"] = s.result.node_completed;
  j["path_length_m"] = s.result.path_length_m;
  j["final_progress_m"] = s.result.final_progress_m;
  j["surfaced"] = s.result.surfaced;
  if (s.result.surfaced)
    j["first_surfaced_time_s"] = std::round(s.result.first_surfaced_time_s * 100.0) / 100.0;
  j["aborted"] = s.result.aborted;
  if (s.result.aborted) {
    j["abort_reason"] = abort_reason_name(s.result.abort_reason);
    j["aborted_at_s"] = tick_time(s.result.aborted_at_s);
    if (s.result.reached_surface_at_s >= 0.0)
      j["reached_surface_at_s"] = tick_time(s.result.reached_surface_at_s);
  }
  j["ticks"] = s.result.ticks;
  if (s.paper_conditions) {
    nlohmann::ordered_json c;
    c["flown"] = "the float core alone, no node, no bus (docs/autopilot.md)";
    c["control_period_s"] = s.period_s;
    c["actuators"] = "ideal: no slew limit, no lag, no propeller limit (plant and autopilot)";
    if (std::isfinite(s.paper_fin_limit_rad)) {
      c["fin_limit_deg"] = std::round(s.paper_fin_limit_rad * 180.0 / M_PI * 1e6) / 1e6;
    } else {
      c["fin_limit_deg"] = nullptr;  // no limit
    }
    c["navigation"] = "exact, unquantised";
    j["paper_conditions"] = c;
  }
  j["steady_from_s"] = s.steady_from_s;
  j["errors_from"] =
      "truth: the plant against the scenario's path; belief_steady: the node's telemetry";
  j["steady"] = metrics_json(s.steady);
  j["full"] = metrics_json(s.full);
  j["belief_steady"] = metrics_json(s.belief_steady);
  nlohmann::ordered_json conv;
  conv["bands"] = {{"cross_track_m", s.convergence_bands.cross_track_m},
                   {"depth_m", s.convergence_bands.depth_m},
                   {"speed_mps", s.convergence_bands.speed_mps},
                   {"hold_s", s.convergence_bands.hold_s}};
  // The first tick inside the band for good (and for hold_s at least); null: never.
  const auto when = [&](double t_s) {
    return t_s < 0.0 ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(tick_time(t_s));
  };
  conv["cross_track_s"] = when(s.convergence.cross_track_s);
  conv["depth_s"] = when(s.convergence.depth_s);
  conv["speed_s"] = when(s.convergence.speed_s);
  j["convergence"] = conv;
  j["world"] = world_json(s.world);
  if (s.result.node_rx.reports > 0) {
    const NodeRxTotals& r = s.result.node_rx;
    nlohmann::ordered_json rx;
    rx["from"] = "NODE_RX_* telemetry: 16-bit counts once a second, summed as differences";
    rx["reports"] = r.reports;
    rx["accepted"] = r.accepted;
    rx["unknown_id"] = r.unknown_id;
    rx["wrong_dlc"] = r.wrong_dlc;
    rx["bad_crc"] = r.bad_crc;
    rx["out_of_range"] = r.out_of_range;
    rx["repeated_counter"] = r.repeated_counter;
    rx["skipped_counter"] = r.skipped_counter;
    rx["unsealed"] = r.unsealed;
    rx["bad_seal"] = r.bad_seal;
    rx["requests_forged"] = r.requests_forged;  // NODE_AUTH: the mission transfer's
    rx["requests_stale"] = r.requests_stale;
    rx["requests_unknown_key"] = r.requests_unknown_key;
    j["node_rx"] = rx;
  }
  os << j.dump(2) << "\n";
}

std::string make_mission_plots(const std::string& dir, const std::string& title) {
  const char* env = std::getenv("AUV_PLOT_DIR");
  const std::string script = std::string(env != nullptr ? env : AUV_PLOT_DIR) + "/mission.gp";
  if (!std::filesystem::exists(script))
    return "plot script " + script + " not found";
  const std::string setup = "dir=" + gnuplot_quoted(dir) + "; name=" + gnuplot_quoted(title);
  const int status = run_program({"gnuplot", "-e", setup, script});
  if (status == -1)
    return "gnuplot is not installed (apt-get install gnuplot-nox); no plots written";
  if (status != 0)
    return "gnuplot failed on " + script + " for " + dir;
  return "";
}

}  // namespace auv::sim
