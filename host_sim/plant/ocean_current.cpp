// Constant, Gauss-Markov and sheared ocean current.
#include "host_sim/plant/ocean_current.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "host_sim/plant/kinematics.hpp"

namespace auv::sim {

OceanCurrent::OceanCurrent(const CurrentConfig& config)
    : config_(config),
      speed_mps_(config.varying ? std::clamp(config.speed_mps, 0.0, config.max_speed_mps)
                                : config.speed_mps),
      direction_rad_(config.direction_rad),
      direction_cos_(std::cos(config.direction_rad)),
      direction_sin_(std::sin(config.direction_rad)),
      rng_(config.seed) {}

Vec3 OceanCurrent::velocity_ned() const {
  return {speed_mps_ * direction_cos_, speed_mps_ * direction_sin_, config_.vertical_mps};
}

Vec3 OceanCurrent::velocity_ned_at(double depth_m) const {
  return sheared() ? at_depth(depth_m).velocity_ned : velocity_ned();
}

CurrentSample OceanCurrent::at_depth(double depth_m) const {
  CurrentSample out;
  if (!sheared()) {
    out.velocity_ned = velocity_ned();
    return out;
  }
  // The speed profile stops at 0 rather than reversing the flow: below that depth the
  // water is still and the speed no longer changes with depth.
  const double unclamped = speed_mps_ + config_.shear_mps_per_m * depth_m;
  const double speed = std::max(0.0, unclamped);
  const double dspeed = unclamped > 0.0 ? config_.shear_mps_per_m : 0.0;
  double c = direction_cos_, s = direction_sin_;
  if (config_.veer_rad_per_m != 0.0) {
    sin_cos(direction_rad_ + config_.veer_rad_per_m * depth_m, s, c);
  }
  const double turn = speed * config_.veer_rad_per_m;  // [m/s per m] across the flow
  out.velocity_ned = {speed * c, speed * s, config_.vertical_mps};
  out.dvel_ddepth_ned = {dspeed * c - turn * s, dspeed * s + turn * c, 0.0};
  return out;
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
  // Exact discretisation of dx = -(x - mean)/T dt + sqrt(2 sigma^2 / T) dW:
  // x' = mean + a (x - mean) + sigma sqrt(1 - a^2) N(0, 1), a = exp(-dt / T); a and the
  // root are kept for the last dt (the plant's step, every time).
  if (dt_s != discretised_dt_s_) {
    discretised_dt_s_ = dt_s;
    speed_decay_ = std::exp(-dt_s / config_.speed_time_constant_s);
    speed_noise_mps_ = config_.speed_sigma_mps * std::sqrt(1.0 - speed_decay_ * speed_decay_);
    direction_decay_ = std::exp(-dt_s / config_.direction_time_constant_s);
    direction_noise_rad_ =
        config_.direction_sigma_rad * std::sqrt(1.0 - direction_decay_ * direction_decay_);
  }
  speed_mps_ = std::clamp(config_.speed_mps + speed_decay_ * (speed_mps_ - config_.speed_mps) +
                              speed_noise_mps_ * standard_normal(),
                          0.0, config_.max_speed_mps);
  direction_rad_ = config_.direction_rad +
                   direction_decay_ * (direction_rad_ - config_.direction_rad) +
                   direction_noise_rad_ * standard_normal();
  direction_cos_ = std::cos(direction_rad_);
  direction_sin_ = std::sin(direction_rad_);
}

}  // namespace auv::sim
