// What `auv-sim mission` writes: DIR/log.csv (a row per tick, 10 Hz unless the run says
// otherwise), DIR/node.csv (the node's status),
// DIR/path.csv (the desired path, sampled), DIR/summary.json, and the PNG plots (gnuplot).
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "host_sim/mission/metrics.hpp"
#include "host_sim/mission/mission_runner.hpp"
#include "host_sim/mission/scenario.hpp"

namespace auv::sim {

/// Decimals that print every tick time of a control period exactly: 1 for 0.1 s, 2 for 0.01 s.
int time_decimals(double period_s);

/// The header line of log.csv.
const char* log_header();
/// One row of log.csv (fixed formatting: equal runs give equal bytes), the time with
/// `time_decimals` decimals.
void write_log_row(std::ostream& os, const MissionTick& tick, int time_decimals = 1);

/// The header line of node.csv: the node's status per tick (not reproducible: it holds
/// measured cycle times).
const char* node_log_header();
/// One row of node.csv.
void write_node_row(std::ostream& os, const MissionTick& tick, int time_decimals = 1);

/// One line on the navigation cut: when the failsafe engaged, how long after the last
/// navigation, and when the node ran again.
std::string failsafe_report(const MissionOptions& options, const MissionResult& result);

/// Points along the path every ~step_m of horizontal length: "x,y,z" rows.
void write_path_samples(std::ostream& os, const std::vector<core::guidance::PathSegment>& path,
                        double step_m);

struct RunSummary {
  std::string scenario;
  std::string controller;        ///< "ann" | "pid"
  std::string gains;             ///< "paper" | "tuned"
  std::string guidance = "los";  ///< "los" | "ilos" | "alos"
  std::string core = "float";    ///< "float" | "fixed": which build of the core flew
  /// Where `core` comes from: "in process" (the node this process ran), or "as given to
  /// auv-fw" over a bus (auv-fw's --core; the bus does not say which core answers).
  std::string core_source = "in process";
  double current_mps = 0, current_dir_deg = 0, duration_s = 0, steady_from_s = 120;
  double period_s = 0.1;           ///< the control period (the log's tick)
  bool paper_conditions = false;   ///< flown under the paper's conditions (paper_conditions.hpp)
  double paper_fin_limit_rad = 0;  ///< their fins' range (infinite: none)
  MissionResult result;
  ErrorMetrics steady, full;   ///< from the truth
  ErrorMetrics belief_steady;  ///< from the node's telemetry
  ConvergenceBands convergence_bands;
  ConvergenceTimes convergence;  ///< from the truth
  Scenario world;                ///< the scenario as flown: its uncertain world goes in the summary
};

/// summary.json.
void write_summary_json(std::ostream& os, const RunSummary& s);

/// Runs gnuplot on scripts/plots/mission.gp for DIR; returns "" or what went wrong.
std::string make_mission_plots(const std::string& dir, const std::string& title);

}  // namespace auv::sim
