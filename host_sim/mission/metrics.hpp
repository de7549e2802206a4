// Path-following metrics of a run: RMS, maximum and peak-to-peak cross-track, depth and
// speed errors and the fraction of ticks with a fin at its limit, over the whole run and
// after convergence; and when each error converged (entered its band for good).
//
// "Steady" is from a time on (the scenario's steady_from_s) and, when the scenario says so
// (settle_after_switch_s > 0), away from the transients of the path's corners: a tick
// counts only while the truth's nearest point is inside a segment (not at an end the vehicle
// has overshot) and that long after the nearest segment last changed. The tick that finds
// the path complete (its last) never counts: past the end there is no track to be across.
//
// kTruth (what a run is judged by): cross-track and depth from the plant's position against
// the scenario's path (truth_track.hpp), speed as the surge through the water against the
// node's reference u_d. kBelief: the node's own telemetry, computed from its navigation;
// under navigation errors the two differ, and the difference is worth seeing.
#pragma once

#include "host_sim/mission/mission_runner.hpp"

namespace auv::sim {

struct ErrorMetrics {
  int samples = 0;
  double cross_track_rms_m = 0, cross_track_max_m = 0;
  double cross_track_p2p_m = 0;  ///< max - min of the signed cross-track (a limit cycle's size)
  double depth_rms_m = 0, depth_max_m = 0;
  double speed_rms_mps = 0, speed_max_mps = 0;
  double rudder_saturated_fraction = 0, stern_saturated_fraction = 0;
};

enum class ErrorSource { kTruth, kBelief };

/// Accumulates ticks with time >= from_s.
class MetricsAccumulator {
 public:
  explicit MetricsAccumulator(double from_s, ErrorSource source = ErrorSource::kTruth,
                              double settle_after_switch_s = 0.0)
      : from_s_(from_s), settle_s_(settle_after_switch_s), source_(source) {}
  void add(const MissionTick& tick);
  [[nodiscard]] ErrorMetrics result() const;

 private:
  double from_s_;
  double settle_s_;
  ErrorSource source_;
  int segment_ = -1;               ///< the truth's segment at the last tick
  double switched_at_s_ = -1e300;  ///< when it last changed (the first tick's is no switch)
  int n_ = 0;
  double min_signed_y_ = 0, max_signed_y_ = 0;
  double sum_y2_ = 0, max_y_ = 0, sum_z2_ = 0, max_z_ = 0, sum_u2_ = 0, max_u_ = 0;
  int rudder_sat_ = 0, stern_sat_ = 0;
};

/// How close to the path "converged" means: the earlier issue's bounds on the steady errors,
/// held for at least hold_s (so that a limit cycle passing through the band at the end of a
/// run does not count).
struct ConvergenceBands {
  double cross_track_m = 0.5;
  double depth_m = 0.2;
  double speed_mps = 0.05;
  double hold_s = 30.0;
};

/// When each truth error entered its band for good: the time of the first tick of the run of
/// ticks inside the band that lasts to the end, and at least hold_s; < 0: never.
struct ConvergenceTimes {
  double cross_track_s = -1.0;
  double depth_s = -1.0;
  double speed_s = -1.0;
};

/// Follows the truth errors (as MetricsAccumulator's kTruth) of every tick.
class ConvergenceTracker {
 public:
  explicit ConvergenceTracker(const ConvergenceBands& bands = {}) : bands_(bands) {}
  void add(const MissionTick& tick);
  [[nodiscard]] ConvergenceTimes result() const;
  [[nodiscard]] const ConvergenceBands& bands() const { return bands_; }

 private:
  /// One error: the start of the current run inside its band (< 0: outside now).
  struct Entry {
    double inside_since_s = -1.0;
    void add(double t_s, double error, double band);
  };
  [[nodiscard]] double held(const Entry& e) const;

  ConvergenceBands bands_;
  Entry cross_track_, depth_, speed_;
  double last_time_s_ = 0.0;
};

}  // namespace auv::sim
