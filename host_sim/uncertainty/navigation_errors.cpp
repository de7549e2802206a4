// Navigation errors per tick.
#include "host_sim/uncertainty/navigation_errors.hpp"

#include <cmath>
#include <numbers>

namespace auv::sim {
namespace {

double wrap_pi(double a) {
  a = std::remainder(a, 2.0 * std::numbers::pi);
  return a <= -std::numbers::pi ? a + 2.0 * std::numbers::pi : a;
}

}  // namespace

NavigationErrorModel::NavigationErrorModel(const NavigationErrors& errors, double period_s)
    : errors_(errors),
      sigma_(errors.white.per_channel()),
      drift_step_m_(errors.drift_m_per_sqrt_s * std::sqrt(period_s)),
      keys_({errors.seed, errors.stream, rng::name_code("navigation")}) {}

NavOutput NavigationErrorModel::at_tick(int k, const NavChannelValues& truth) {
  const auto tick = static_cast<std::uint64_t>(k);
  if (drift_step_m_ > 0.0 && k > 0) {
    drift_north_m_ += drift_step_m_ * keys_.sub(rng::name_code("drift.north")).normal(tick);
    drift_east_m_ += drift_step_m_ * keys_.sub(rng::name_code("drift.east")).normal(tick);
  }
  NavChannelValues measured = truth;
  for (std::size_t c = 0; c < kNavChannelCount; ++c) {
    double noise = 0.0;
    if (sigma_[c] > 0.0) {
      const auto channel = static_cast<NavChannel>(c);
      noise = sigma_[c] * keys_.sub(rng::name_code(nav_channel_key(channel))).normal(tick);
    }
    measured[c] += noise + errors_.bias[c];
  }
  measured[static_cast<std::size_t>(NavChannel::kNorth)] += drift_north_m_;
  measured[static_cast<std::size_t>(NavChannel::kEast)] += drift_east_m_;
  for (const NavChannel a : {NavChannel::kRoll, NavChannel::kYaw}) {
    measured[static_cast<std::size_t>(a)] = wrap_pi(measured[static_cast<std::size_t>(a)]);
  }

  delayed_.push_back(measured);
  while (static_cast<int>(delayed_.size()) > errors_.latency_ticks + 1) {
    delayed_.pop_front();
  }
  NavOutput out;
  out.values = delayed_.front();  // tick k - latency, or the first sample before then
  if (errors_.drop_rate > 0.0) {
    const bool drop = keys_.sub(rng::name_code("drop")).uniform(tick) < errors_.drop_rate;
    out.send = !(drop && consecutive_drops_ < errors_.max_consecutive_drops);
  }
  consecutive_drops_ = out.send ? 0 : consecutive_drops_ + 1;
  return out;
}

}  // namespace auv::sim
