// The monitors, in the order they are checked: a tick that trips several names the first.
#include "firmware/node/mission_monitor.hpp"

namespace auv::node::inline AUV_CORE_VARIANT {
namespace {

float magnitude(float x) {
  return x < 0.0f ? -x : x;
}

bool positive_or_off(float x) {
  return x >= 0.0f;  // also refuses NaN
}

}  // namespace

const char* validate(const MonitorLimits& l) {
  const float all[] = {l.arm_tracking_after_s,  l.cross_track_limit_m, l.cross_track_time_s,
                       l.progress_window_s,     l.progress_min_m,      l.max_depth_m,
                       l.max_roll_rad,          l.max_pitch_rad,       l.mission_time_s,
                       l.navigation_lost_time_s};
  for (const float x : all) {
    if (!positive_or_off(x)) {
      return "a monitor limit is negative or not a number";
    }
  }
  if (!(l.box_north_min_m <= l.box_north_max_m) || !(l.box_east_min_m <= l.box_east_max_m)) {
    return "the operating box has a minimum above its maximum";
  }
  return "";
}

void MissionMonitor::reset() {
  tripped_ = AbortReason::None;
  cross_track_high_ = false;
  window_open_ = false;
  rearm_pending_ = false;
  tracking_from_s_ = 0.0f;
}

AbortReason MissionMonitor::update(const MonitorInputs& in) {
  if (rearm_pending_) {
    rearm_pending_ = false;
    tracking_from_s_ = in.run_time_s;
    cross_track_high_ = false;
    window_open_ = false;
  }
  if (tripped_ == AbortReason::None) {
    tripped_ = check(in);
  }
  return tripped_;
}

AbortReason MissionMonitor::check(const MonitorInputs& in) {
  const MonitorLimits& l = limits_;
  if (l.navigation_lost_time_s > 0.0f && in.navigation_lost_s > l.navigation_lost_time_s) {
    return AbortReason::NavigationLost;
  }
  if (l.mission_time_s > 0.0f && in.run_time_s > l.mission_time_s) {
    return AbortReason::MissionTime;
  }
  if (!in.navigation) {
    // Without a reading there is nothing to judge; the monitors of the reading wait for the
    // next one (an excursion's time keeps running: a gap in it does not end it).
    return AbortReason::None;
  }
  if (l.max_depth_m > 0.0f && in.depth_m > l.max_depth_m) {
    return AbortReason::Depth;
  }
  const bool box_on = l.box_north_min_m < l.box_north_max_m && l.box_east_min_m < l.box_east_max_m;
  if (box_on && (in.north_m < l.box_north_min_m || in.north_m > l.box_north_max_m ||
                 in.east_m < l.box_east_min_m || in.east_m > l.box_east_max_m)) {
    return AbortReason::OperatingBox;
  }
  if ((l.max_roll_rad > 0.0f && magnitude(in.roll_rad) > l.max_roll_rad) ||
      (l.max_pitch_rad > 0.0f && magnitude(in.pitch_rad) > l.max_pitch_rad)) {
    return AbortReason::Attitude;
  }
  if (in.run_time_s - tracking_from_s_ < l.arm_tracking_after_s) {
    return AbortReason::None;
  }
  if (l.cross_track_time_s > 0.0f && l.cross_track_limit_m > 0.0f) {
    if (magnitude(in.cross_track_m) > l.cross_track_limit_m) {
      if (!cross_track_high_) {
        cross_track_high_ = true;
        cross_track_high_since_s_ = in.run_time_s;
      } else if (in.run_time_s - cross_track_high_since_s_ > l.cross_track_time_s) {
        return AbortReason::CrossTrack;
      }
    } else {
      cross_track_high_ = false;
    }
  }
  if (l.progress_window_s > 0.0f && l.progress_min_m > 0.0f) {
    if (!window_open_) {
      window_open_ = true;
      window_start_s_ = in.run_time_s;
      window_start_progress_m_ = in.progress_m;
    } else if (in.run_time_s - window_start_s_ >= l.progress_window_s) {
      if (in.progress_m - window_start_progress_m_ < l.progress_min_m) {
        return AbortReason::NoProgress;
      }
      window_start_s_ = in.run_time_s;  // the next window starts where this one ended
      window_start_progress_m_ = in.progress_m;
    }
  }
  return AbortReason::None;
}

}  // namespace auv::node::inline AUV_CORE_VARIANT
