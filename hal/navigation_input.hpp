// The node's view of its navigation: seven parts (position, depth, attitude, body velocity,
// body rates, ground velocity, and the grid origin the position is relative to), each with
// its own validity, gathered into one NavSample (hal/nav_sample.hpp) and its origin.
//
// Implementations: the node's CAN input (the six NAV frames,
// firmware/node/can_navigation_input.hpp); a bare-metal board could read an INS directly.
#pragma once

#include <cstdint>

#include "hal/nav_sample.hpp"

namespace auv::hal {

namespace nav_part {
inline constexpr std::uint8_t kPosition = 1u << 0;
inline constexpr std::uint8_t kDepth = 1u << 1;
inline constexpr std::uint8_t kAttitude = 1u << 2;
inline constexpr std::uint8_t kBodyVelocity = 1u << 3;
inline constexpr std::uint8_t kBodyRates = 1u << 4;
inline constexpr std::uint8_t kGroundVelocity = 1u << 5;
inline constexpr std::uint8_t kOrigin = 1u << 6;
inline constexpr std::uint8_t kAll = 0x7F;
}  // namespace nav_part

struct NavReading {
  /// The latest value of every part (zero for a part never received); sample.valid is
  /// true when every part's latest value said valid.
  NavSample sample{};
  /// The point of the 1 km grid (mission coordinates) the sample's north and east are from.
  std::int32_t origin_north_km = 0;
  std::int32_t origin_east_km = 0;
  std::uint8_t updated = 0;  ///< nav_part bits received since the last complete reading
  std::uint8_t valid = 0;    ///< nav_part bits whose latest value said valid

  /// Every part arrived since the last complete reading was taken.
  [[nodiscard]] bool complete() const { return updated == nav_part::kAll; }
};

class NavigationInput {
 public:
  /// The current reading. Parts accumulate until all seven have arrived (so a set split
  /// across two ticks still completes); taking a complete reading starts the next one.
  virtual NavReading take() = 0;

 protected:
  NavigationInput() = default;
  NavigationInput(const NavigationInput&) = default;
  NavigationInput& operator=(const NavigationInput&) = default;
  ~NavigationInput() = default;
};

}  // namespace auv::hal
