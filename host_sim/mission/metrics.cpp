// Error metrics.
#include "host_sim/mission/metrics.hpp"

#include <algorithm>
#include <cmath>

namespace auv::sim {

void MetricsAccumulator::add(const MissionTick& tick) {
  if (segment_ >= 0 && tick.track.segment != segment_)
    switched_at_s_ = tick.time_s;
  segment_ = tick.track.segment;
  if (tick.time_s < from_s_ - 1e-9)
    return;
  // A corner's transient: from the vehicle passing the end of a segment (the truth's point
  // stays at the corner while it overshoots) to settle_s after the truth's point moved on.
  if (settle_s_ > 0.0 && (tick.track.beyond_end || tick.time_s < switched_at_s_ + settle_s_ - 1e-9))
    return;
  const auto& t = tick.autopilot.telemetry;
  // The tick that finds the path complete ends the run and is flown no more: the truth's
  // nearest point is then the path's end, which the vehicle has passed, and the distance
  // to it is along the track (0.14 m on the spiral at 1.5 m/s), not across it.
  if (t.complete)
    return;
  const bool truth = source_ == ErrorSource::kTruth;
  const double ey = truth ? tick.track.cross_track_m : t.cross_track_m;
  const double ez = truth ? tick.track.depth_error_m : t.vertical_track_m;
  const double eu = truth ? tick.surge_rel_mps - t.surge_ref_mps : t.speed_error_mps;
  min_signed_y_ = n_ == 0 ? ey : std::min(min_signed_y_, ey);
  max_signed_y_ = n_ == 0 ? ey : std::max(max_signed_y_, ey);
  ++n_;
  sum_y2_ += ey * ey;
  sum_z2_ += ez * ez;
  sum_u2_ += eu * eu;
  max_y_ = std::max(max_y_, std::fabs(ey));
  max_z_ = std::max(max_z_, std::fabs(ez));
  max_u_ = std::max(max_u_, std::fabs(eu));
  rudder_sat_ += t.rudder_saturated ? 1 : 0;
  stern_sat_ += t.stern_saturated ? 1 : 0;
}

ErrorMetrics MetricsAccumulator::result() const {
  ErrorMetrics m;
  m.samples = n_;
  if (n_ == 0)
    return m;
  m.cross_track_rms_m = std::sqrt(sum_y2_ / n_);
  m.cross_track_max_m = max_y_;
  m.cross_track_p2p_m = max_signed_y_ - min_signed_y_;
  m.depth_rms_m = std::sqrt(sum_z2_ / n_);
  m.depth_max_m = max_z_;
  m.speed_rms_mps = std::sqrt(sum_u2_ / n_);
  m.speed_max_mps = max_u_;
  m.rudder_saturated_fraction = static_cast<double>(rudder_sat_) / n_;
  m.stern_saturated_fraction = static_cast<double>(stern_sat_) / n_;
  return m;
}

void ConvergenceTracker::Entry::add(double t_s, double error, double band) {
  if (!(std::fabs(error) <= band)) {
    inside_since_s = -1.0;
  } else if (inside_since_s < 0.0) {
    inside_since_s = t_s;
  }
}

void ConvergenceTracker::add(const MissionTick& tick) {
  last_time_s_ = tick.time_s;
  cross_track_.add(tick.time_s, tick.track.cross_track_m, bands_.cross_track_m);
  depth_.add(tick.time_s, tick.track.depth_error_m, bands_.depth_m);
  speed_.add(tick.time_s, tick.surge_rel_mps - tick.autopilot.telemetry.surge_ref_mps,
             bands_.speed_mps);
}

double ConvergenceTracker::held(const Entry& e) const {
  const bool long_enough =
      e.inside_since_s >= 0.0 && last_time_s_ - e.inside_since_s >= bands_.hold_s;
  return long_enough ? e.inside_since_s : -1.0;
}

ConvergenceTimes ConvergenceTracker::result() const {
  return {held(cross_track_), held(depth_), held(speed_)};
}

}  // namespace auv::sim
