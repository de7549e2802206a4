// The monitors, in the order they are checked: a tick that trips several names the first.
#include "firmware/node/mission_monitor.hpp"

#include "firmware/node/node_real.hpp"
#include "firmware/protocol/float_order.hpp"

namespace auv::node::inline AUV_CORE_VARIANT {
namespace {

using Large = core::LargeReal;

core::Real magnitude(core::Real x) {
  return x < core::R(0) ? -x : x;
}

/// A limit in the format T, keeping its sign (Scaled, mission_monitor.hpp).
template <class T>
T limit_of(float x) {
  const T q = real_of<T>(x);
#if defined(AUV_CORE_FIXED)
  if (q == T{}) {
    if (protocol::float_less(0.0f, x)) {
      return T::epsilon();
    }
    if (protocol::float_less(x, 0.0f)) {
      return -T::epsilon();
    }
  }
#endif
  return q;
}

}  // namespace

MissionMonitor::Scaled MissionMonitor::scaled(const MonitorLimits& l) {
  Scaled s{};
  s.arm_tracking_after_s = limit_of<Large>(l.arm_tracking_after_s);
  s.cross_track_time_s = limit_of<Large>(l.cross_track_time_s);
  s.progress_window_s = limit_of<Large>(l.progress_window_s);
  s.progress_min_m = limit_of<Large>(l.progress_min_m);
  s.box_north_min_m = limit_of<Large>(l.box_north_min_m);
  s.box_north_max_m = limit_of<Large>(l.box_north_max_m);
  s.box_east_min_m = limit_of<Large>(l.box_east_min_m);
  s.box_east_max_m = limit_of<Large>(l.box_east_max_m);
  s.mission_time_s = limit_of<Large>(l.mission_time_s);
  s.navigation_lost_time_s = limit_of<Large>(l.navigation_lost_time_s);
  s.cross_track_limit_m = limit_of<core::Real>(l.cross_track_limit_m);
  s.max_depth_m = limit_of<core::Real>(l.max_depth_m);
  s.max_roll_rad = limit_of<core::Real>(l.max_roll_rad);
  s.max_pitch_rad = limit_of<core::Real>(l.max_pitch_rad);
  return s;
}

void MissionMonitor::reset() {
  tripped_ = AbortReason::None;
  cross_track_high_ = false;
  window_open_ = false;
  rearm_pending_ = false;
  tracking_from_s_ = core::RL(0);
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
  const Scaled& l = scaled_;
  const Large zero = core::RL(0);
  if (l.navigation_lost_time_s > zero && in.navigation_lost_s > l.navigation_lost_time_s) {
    return AbortReason::NavigationLost;
  }
  if (l.mission_time_s > zero && in.run_time_s > l.mission_time_s) {
    return AbortReason::MissionTime;
  }
  if (!in.navigation) {
    // Without a reading there is nothing to judge; the monitors of the reading wait for the
    // next one (an excursion's time keeps running: a gap in it does not end it).
    return AbortReason::None;
  }
  if (l.max_depth_m > core::R(0) && in.depth_m > l.max_depth_m) {
    return AbortReason::Depth;
  }
  const bool box_on = l.box_north_min_m < l.box_north_max_m && l.box_east_min_m < l.box_east_max_m;
  if (box_on && (in.north_m < l.box_north_min_m || in.north_m > l.box_north_max_m ||
                 in.east_m < l.box_east_min_m || in.east_m > l.box_east_max_m)) {
    return AbortReason::OperatingBox;
  }
  if ((l.max_roll_rad > core::R(0) && magnitude(in.roll_rad) > l.max_roll_rad) ||
      (l.max_pitch_rad > core::R(0) && magnitude(in.pitch_rad) > l.max_pitch_rad)) {
    return AbortReason::Attitude;
  }
  if (in.run_time_s - tracking_from_s_ < l.arm_tracking_after_s) {
    return AbortReason::None;
  }
  if (l.cross_track_time_s > zero && l.cross_track_limit_m > core::R(0)) {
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
  if (l.progress_window_s > zero && l.progress_min_m > zero) {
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
