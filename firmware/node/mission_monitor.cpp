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

/// A limit (a parameter's float) in the monitors' arithmetic. A limit keeps its sign (at
/// least one step of the format from 0): a monitor is off only when its float is 0, and a
/// box edge below 0 stays below.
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

/// Times, positions, progress.
Large limit(float x) {
  return limit_of<Large>(x);
}

/// Attitude, depth, cross-track (in Real: 1.5e-5 steps).
core::Real fine_limit(float x) {
  return limit_of<core::Real>(x);
}

}  // namespace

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
  const MonitorLimits& f = limits_;
  const Large zero = core::RL(0);
  if (limit(f.navigation_lost_time_s) > zero &&
      in.navigation_lost_s > limit(f.navigation_lost_time_s)) {
    return AbortReason::NavigationLost;
  }
  if (limit(f.mission_time_s) > zero && in.run_time_s > limit(f.mission_time_s)) {
    return AbortReason::MissionTime;
  }
  if (!in.navigation) {
    // Without a reading there is nothing to judge; the monitors of the reading wait for the
    // next one (an excursion's time keeps running: a gap in it does not end it).
    return AbortReason::None;
  }
  if (fine_limit(f.max_depth_m) > core::R(0) && in.depth_m > fine_limit(f.max_depth_m)) {
    return AbortReason::Depth;
  }
  const bool box_on = limit(f.box_north_min_m) < limit(f.box_north_max_m) &&
                      limit(f.box_east_min_m) < limit(f.box_east_max_m);
  if (box_on && (in.north_m < limit(f.box_north_min_m) || in.north_m > limit(f.box_north_max_m) ||
                 in.east_m < limit(f.box_east_min_m) || in.east_m > limit(f.box_east_max_m))) {
    return AbortReason::OperatingBox;
  }
  if ((fine_limit(f.max_roll_rad) > core::R(0) &&
       magnitude(in.roll_rad) > fine_limit(f.max_roll_rad)) ||
      (fine_limit(f.max_pitch_rad) > core::R(0) &&
       magnitude(in.pitch_rad) > fine_limit(f.max_pitch_rad))) {
    return AbortReason::Attitude;
  }
  if (in.run_time_s - tracking_from_s_ < limit(f.arm_tracking_after_s)) {
    return AbortReason::None;
  }
  if (limit(f.cross_track_time_s) > zero && fine_limit(f.cross_track_limit_m) > core::R(0)) {
    if (magnitude(in.cross_track_m) > fine_limit(f.cross_track_limit_m)) {
      if (!cross_track_high_) {
        cross_track_high_ = true;
        cross_track_high_since_s_ = in.run_time_s;
      } else if (in.run_time_s - cross_track_high_since_s_ > limit(f.cross_track_time_s)) {
        return AbortReason::CrossTrack;
      }
    } else {
      cross_track_high_ = false;
    }
  }
  if (limit(f.progress_window_s) > zero && limit(f.progress_min_m) > zero) {
    if (!window_open_) {
      window_open_ = true;
      window_start_s_ = in.run_time_s;
      window_start_progress_m_ = in.progress_m;
    } else if (in.run_time_s - window_start_s_ >= limit(f.progress_window_s)) {
      if (in.progress_m - window_start_progress_m_ < limit(f.progress_min_m)) {
        return AbortReason::NoProgress;
      }
      window_start_s_ = in.run_time_s;  // the next window starts where this one ended
      window_start_progress_m_ = in.progress_m;
    }
  }
  return AbortReason::None;
}

}  // namespace auv::node::inline AUV_CORE_VARIANT
