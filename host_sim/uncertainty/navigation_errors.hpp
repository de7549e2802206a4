// The navigation error model: turns the plant's truth, channel by channel, into what a
// DVL-aided INS would put on the NAV frames at each tick: white noise, constant biases, a
// random-walk drift of the horizontal position, latency in whole ticks and dropped ticks.
//
// Every random value is keyed by (seed, stream, channel, tick) (keyed_random.hpp), so two
// autopilots flying the same draw see the same errors at the same tick whatever they do.
// Order per tick k: the truth of tick k gets its errors (noise and bias of tick k, the drift
// accumulated to tick k); the NAV frames of tick k carry the errored sample of tick
// k - latency (the first one before that); the drop decision belongs to tick k.
#pragma once

#include <deque>

#include "host_sim/uncertainty/keyed_random.hpp"
#include "host_sim/uncertainty/perturbations.hpp"

namespace auv::sim {

struct NavOutput {
  bool send = true;           ///< false: this tick's NAV frames are dropped
  NavChannelValues values{};  ///< what the frames carry (SI units)
};

class NavigationErrorModel {
 public:
  /// period_s: the tick (drift grows with sqrt of time).
  NavigationErrorModel(const NavigationErrors& errors, double period_s);

  /// Tick k's output for tick k's truth. Call once per tick, k = 0, 1, 2, ...
  NavOutput at_tick(int k, const NavChannelValues& truth);

  /// The drift accumulated so far [m] (north, east), for the log.
  [[nodiscard]] double drift_north_m() const { return drift_north_m_; }
  [[nodiscard]] double drift_east_m() const { return drift_east_m_; }

 private:
  NavigationErrors errors_;
  NavChannelValues sigma_{};
  double drift_step_m_;
  rng::KeyedStream keys_;
  std::array<rng::KeyedStream, kNavChannelCount> channel_keys_;  ///< per channel, made once
  rng::KeyedStream drift_north_keys_, drift_east_keys_, drop_keys_;
  std::deque<NavChannelValues> delayed_;  ///< the last latency + 1 errored samples
  double drift_north_m_ = 0.0;
  double drift_east_m_ = 0.0;
  int consecutive_drops_ = 0;
};

}  // namespace auv::sim
