// Mission supervision: watches the mission itself, not only the navigation's freshness
// (that is the NavWatchdog's job). Each monitor has its own limits; the first one that
// trips names the reason for the abort. The checks follow LSTS DUNE's path-control
// monitors (cross-track above a limit for a time, along-track progress) and the operational
// limits every AUV keeps (depth, operating box, attitude, mission time).
//
// Time is the time since RUN began (the node's tick time), in seconds. A monitor with a limit
// of 0 is off (cross-track: its limit or its time; progress: its window or its minimum; the
// operating box: when its north or east span is empty), so that each limit can be set alone
// over the bus (node_parameters.hpp, parameters 9-22). The defaults are
// for a vehicle that is lost, not one that tracks badly: 25 m off the path for a minute, less
// than 10 m of progress in a minute (the paper mission makes 108).
#pragma once

#include <cstdint>

#include "firmware/core/real.hpp"
#include "firmware/core/variant.hpp"
#include "firmware/node/node_parameters.hpp"
#include "firmware/protocol/enums.hpp"

namespace auv::node::inline AUV_CORE_VARIANT {

/// What one tick shows the monitors. LargeReal for the times (to a week), the positions and
/// the progress (to 1,000 km): Q23.8 in the fixed build, 3.9 ms and 3.9 mm steps; Real
/// (Q15.16) for the attitude, the depth and the cross-track. float in the float build.
struct MonitorInputs {
  core::LargeReal run_time_s = core::RL(0);  ///< since RUN began
  bool navigation = false;  ///< this tick had a fresh, valid reading (the rest is its)
  core::Real cross_track_m = core::R(0);
  core::LargeReal progress_m = core::RL(0);  ///< along the whole path
  core::Real depth_m = core::R(0);
  core::LargeReal north_m = core::RL(0);
  core::LargeReal east_m = core::RL(0);
  core::Real roll_rad = core::R(0);
  core::Real pitch_rad = core::R(0);
  core::LargeReal navigation_lost_s =
      core::RL(0);  ///< how long the node has been in failsafe (0: not)
};

class MissionMonitor {
 public:
  explicit MissionMonitor(const MonitorLimits& limits = {})
      : limits_(limits), scaled_(scaled(limits)) {}

  void configure(const MonitorLimits& limits) {
    limits_ = limits;
    scaled_ = scaled(limits);
  }
  [[nodiscard]] const MonitorLimits& limits() const { return limits_; }

  /// A new run: every timer and window starts again.
  void reset();
  /// The flown path was switched in flight: a new approach, like a start. The tracking
  /// monitors (cross-track, progress) are armed again arm_tracking_after_s after the next
  /// update, and the progress window opens on the new path's progress; the others go on.
  void path_switched() { rearm_pending_ = true; }

  /// One tick. The first monitor that trips gives the reason; kNone while all hold. After
  /// a trip the reason stays until reset().
  AbortReason update(const MonitorInputs& in);

  [[nodiscard]] AbortReason tripped() const { return tripped_; }

 private:
  AbortReason check(const MonitorInputs& in);

  /// The limits in the monitors' arithmetic, converted once: times, positions and progress
  /// LargeReal, attitude, depth and cross-track Real. A limit keeps its sign (at least one
  /// step of the format from 0): a monitor is off only when its float is 0.
  struct Scaled {
    core::LargeReal arm_tracking_after_s, cross_track_time_s, progress_window_s, progress_min_m;
    core::LargeReal box_north_min_m, box_north_max_m, box_east_min_m, box_east_max_m;
    core::LargeReal mission_time_s, navigation_lost_time_s;
    core::Real cross_track_limit_m, max_depth_m, max_roll_rad, max_pitch_rad;
  };
  [[nodiscard]] static Scaled scaled(const MonitorLimits& limits);

  MonitorLimits limits_;
  Scaled scaled_;
  AbortReason tripped_ = AbortReason::None;
  bool cross_track_high_ = false;
  core::LargeReal cross_track_high_since_s_ = core::RL(0);
  bool window_open_ = false;
  bool rearm_pending_ = false;
  core::LargeReal tracking_from_s_ = core::RL(0);  ///< the run's start, or the last switch
  core::LargeReal window_start_s_ = core::RL(0);
  core::LargeReal window_start_progress_m_ = core::RL(0);
};

}  // namespace auv::node::inline AUV_CORE_VARIANT
