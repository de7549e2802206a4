// Navigation errors per tick.
#include "host_sim/uncertainty/navigation_errors.hpp"

#include <array>
#include <cmath>
#include <numbers>

namespace auv::sim {
namespace {

double wrap_pi(double a) {
  a = std::remainder(a, 2.0 * std::numbers::pi);
  return a <= -std::numbers::pi ? a + 2.0 * std::numbers::pi : a;
}

std::array<rng::KeyedStream, kNavChannelCount> make_channel_keys(const rng::KeyedStream& keys) {
  std::array<rng::KeyedStream, kNavChannelCount> out{
      rng::KeyedStream(0), rng::KeyedStream(0), rng::KeyedStream(0), rng::KeyedStream(0),
      rng::KeyedStream(0), rng::KeyedStream(0), rng::KeyedStream(0), rng::KeyedStream(0),
      rng::KeyedStream(0), rng::KeyedStream(0), rng::KeyedStream(0), rng::KeyedStream(0),
      rng::KeyedStream(0), rng::KeyedStream(0), rng::KeyedStream(0)};
  for (std::size_t c = 0; c < kNavChannelCount; ++c)
    out[c] = keys.sub(rng::name_code(nav_channel_key(static_cast<NavChannel>(c))));
  return out;
}

}  // namespace

NavigationErrorModel::NavigationErrorModel(const NavigationErrors& errors, double period_s)
    : errors_(errors),
      sigma_(errors.white.per_channel()),
      drift_step_m_(errors.drift_m_per_sqrt_s * std::sqrt(period_s)),
      keys_({errors.seed, errors.stream, rng::name_code("navigation")}),
      channel_keys_(make_channel_keys(keys_)),
      drift_north_keys_(keys_.sub(rng::name_code("drift.north"))),
      drift_east_keys_(keys_.sub(rng::name_code("drift.east"))),
      drop_keys_(keys_.sub(rng::name_code("drop"))) {}

NavOutput NavigationErrorModel::at_tick(int k, const NavChannelValues& truth) {
  const auto tick = static_cast<std::uint64_t>(k);
  if (drift_step_m_ > 0.0 && k > 0) {
    drift_north_m_ += drift_step_m_ * drift_north_keys_.normal(tick);
    drift_east_m_ += drift_step_m_ * drift_east_keys_.normal(tick);
  }
  NavChannelValues measured = truth;
  for (std::size_t c = 0; c < kNavChannelCount; ++c) {
    double noise = 0.0;
    if (sigma_[c] > 0.0)
      noise = sigma_[c] * channel_keys_[c].normal(tick);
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
    const bool drop = drop_keys_.uniform(tick) < errors_.drop_rate;
    out.send = !(drop && consecutive_drops_ < errors_.max_consecutive_drops);
  }
  consecutive_drops_ = out.send ? 0 : consecutive_drops_ + 1;
  return out;
}

}  // namespace auv::sim
