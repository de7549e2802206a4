// Path-following metrics of a run: RMS and maximum cross-track, depth and speed errors and
// the fraction of ticks with a fin at its limit, over the whole run and after convergence.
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
  double depth_rms_m = 0, depth_max_m = 0;
  double speed_rms_mps = 0, speed_max_mps = 0;
  double rudder_saturated_fraction = 0, stern_saturated_fraction = 0;
};

enum class ErrorSource { kTruth, kBelief };

/// Accumulates ticks with time >= from_s.
class MetricsAccumulator {
 public:
  explicit MetricsAccumulator(double from_s, ErrorSource source = ErrorSource::kTruth)
      : from_s_(from_s), source_(source) {}
  void add(const MissionTick& tick);
  [[nodiscard]] ErrorMetrics result() const;

 private:
  double from_s_;
  ErrorSource source_;
  int n_ = 0;
  double sum_y2_ = 0, max_y_ = 0, sum_z2_ = 0, max_z_ = 0, sum_u2_ = 0, max_u_ = 0;
  int rudder_sat_ = 0, stern_sat_ = 0;
};

}  // namespace auv::sim
