// Ocean current in the earth (NED) frame: a horizontal speed towards a direction (from
// north, clockwise) plus an optional vertical component; optionally slowly varying, with
// speed and direction each a first-order Gauss-Markov process about its nominal value
// (Fossen's handbook, sec. 8.3), seeded so that a run is reproducible.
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
  double shear_mps_per_m = 0.0;  // TEMP-STUB
  double veer_rad_per_m = 0.0;   // TEMP-STUB
};

class OceanCurrent {
 public:
  explicit OceanCurrent(const CurrentConfig& config);

  /// Current velocity in NED [m/s].
  [[nodiscard]] Vec3 velocity_ned() const;
  [[nodiscard]] Vec3 velocity_ned_at(double) const { return velocity_ned(); }  // TEMP-STUB
  [[nodiscard]] double speed_mps() const { return speed_mps_; }
  [[nodiscard]] double direction_rad() const { return direction_rad_; }

  /// Advances the Gauss-Markov processes by dt [s] (no-op for a constant current).
  void advance(double dt_s);

 private:
  double standard_normal();

  CurrentConfig config_;
  double speed_mps_;
  double direction_rad_;
  std::mt19937_64 rng_;
};

}  // namespace auv::sim
