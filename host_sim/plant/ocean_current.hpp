// Ocean current in the earth (NED) frame: a horizontal speed towards a direction (from
// north, clockwise) plus an optional vertical component; optionally slowly varying, with
// speed and direction each a first-order Gauss-Markov process about its nominal value
// (Fossen's handbook, sec. 8.3), seeded so that a run is reproducible; optionally sheared:
// speed and direction change linearly with depth (docs/vehicle-model.md).
#pragma once

#include <cstdint>
#include <random>

#include "host_sim/plant/eigen_types.hpp"

namespace auv::sim {

struct CurrentConfig {
  double speed_mps = 0.0;      ///< nominal horizontal speed
  double direction_rad = 0.0;  ///< the direction the water flows towards
  double vertical_mps = 0.0;   ///< down positive
  bool varying = false;        ///< Gauss-Markov variation on/off
  double speed_time_constant_s = 300.0;
  double speed_sigma_mps = 0.05;  ///< stationary standard deviation of the speed
  double direction_time_constant_s = 300.0;
  double direction_sigma_rad = 0.17;  ///< stationary standard deviation of the direction
  double max_speed_mps = 1.0;         ///< the varying speed stays in [0, max_speed_mps]
  std::uint64_t seed = 1;
  /// Change of the horizontal speed per metre of depth: speed(z) = max(0, speed + shear z)
  /// with speed the surface value above (nominal or Gauss-Markov) [m/s per m].
  double shear_mps_per_m = 0.0;
  /// Turn of the direction per metre of depth, clockwise seen from above: direction(z) =
  /// direction + veer z [rad/m].
  double veer_rad_per_m = 0.0;
};

/// The current at one depth and its derivative with respect to depth, both in NED.
struct CurrentSample {
  Vec3 velocity_ned = Vec3::Zero();     ///< [m/s]
  Vec3 dvel_ddepth_ned = Vec3::Zero();  ///< [m/s per m]
};

class OceanCurrent {
 public:
  explicit OceanCurrent(const CurrentConfig& config);

  /// Current velocity in NED [m/s] at the surface (z = 0): everywhere, without shear.
  [[nodiscard]] Vec3 velocity_ned() const;
  /// Current velocity in NED [m/s] at `depth_m` (z, down positive).
  [[nodiscard]] Vec3 velocity_ned_at(double depth_m) const;
  /// The current and its depth gradient at `depth_m`.
  [[nodiscard]] CurrentSample at_depth(double depth_m) const;
  /// True when the current changes with depth (shear or veer not 0).
  [[nodiscard]] bool sheared() const {
    return config_.shear_mps_per_m != 0.0 || config_.veer_rad_per_m != 0.0;
  }
  [[nodiscard]] double speed_mps() const { return speed_mps_; }
  [[nodiscard]] double direction_rad() const { return direction_rad_; }

  /// Advances the Gauss-Markov processes by dt [s] (no-op for a constant current).
  void advance(double dt_s);

 private:
  double standard_normal();

  CurrentConfig config_;
  double speed_mps_;
  double direction_rad_;
  double direction_cos_, direction_sin_;  // of direction_rad_, formed when it changes
  std::mt19937_64 rng_;
  // The Gauss-Markov discretisation for the last dt (advance() is called with one dt).
  double discretised_dt_s_ = -1.0;
  double speed_decay_ = 0.0, speed_noise_mps_ = 0.0;
  double direction_decay_ = 0.0, direction_noise_rad_ = 0.0;
};

}  // namespace auv::sim
