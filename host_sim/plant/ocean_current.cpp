// Constant or Gauss-Markov ocean current.
#include "host_sim/plant/ocean_current.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace auv::sim {

OceanCurrent::OceanCurrent(const CurrentConfig& config)
    : config_(config),
      speed_mps_(config.varying ? std::clamp(config.speed_mps, 0.0, config.max_speed_mps)
                                : config.speed_mps),
      direction_rad_(config.direction_rad),
      rng_(config.seed) {}

Vec3 OceanCurrent::velocity_ned() const {
  return {speed_mps_ * std::cos(direction_rad_), speed_mps_ * std::sin(direction_rad_),
          config_.vertical_mps};
}

double OceanCurrent::standard_normal() {
  // Box-Muller on the engine's raw 53-bit output, so the sequence depends only on the
  // seed and not on the standard library's distribution implementation.
  constexpr double kScale = 1.0 / 9007199254740992.0;  // 2^-53
  const double u1 = (static_cast<double>(rng_() >> 11) + 0.5) * kScale;
  const double u2 = (static_cast<double>(rng_() >> 11) + 0.5) * kScale;
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

void OceanCurrent::advance(double dt_s) {
  if (!config_.varying) {
    return;
  }
  // Exact discretisation of dx = -(x - mean)/T dt + sqrt(2 sigma^2 / T) dW.
  const auto step = [&](double x, double mean, double tau, double sigma) {
    const double a = std::exp(-dt_s / tau);
    return mean + a * (x - mean) + sigma * std::sqrt(1.0 - a * a) * standard_normal();
  };
  speed_mps_ = std::clamp(
      step(speed_mps_, config_.speed_mps, config_.speed_time_constant_s, config_.speed_sigma_mps),
      0.0, config_.max_speed_mps);
  direction_rad_ = step(direction_rad_, config_.direction_rad, config_.direction_time_constant_s,
                        config_.direction_sigma_rad);
}

}  // namespace auv::sim
