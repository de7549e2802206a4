// Navigation watchdog: how old the last complete, valid navigation reading is.
//
// Fresh: a complete reading (all six parts) that says valid came this tick. Holding: none
// this tick, but the last is younger than the timeout (the node holds its command). Lost:
// the last is timeout or older (stale), or the last complete reading said invalid; the
// node goes to failsafe. Time is the node's tick time (SYNC tick * period in lockstep, the
// tick deadline in real time), so in lockstep the watchdog is exact: a cut right after
// tick k is stale at tick k + 3 (0.3 s).
#pragma once

#include <cstdint>

#include "firmware/core/variant.hpp"
#include "hal/clock.hpp"

namespace auv::node::inline AUV_CORE_VARIANT {

enum class NavHealth : std::uint8_t { kFresh, kHolding, kLost };

struct NavStatus {
  NavHealth health = NavHealth::kLost;
  bool stale = true;     ///< no fresh reading for timeout or longer (or never)
  bool invalid = false;  ///< the last complete reading said invalid
};

class NavWatchdog {
 public:
  explicit NavWatchdog(hal::Micros timeout_us) : timeout_us_(timeout_us) {}

  /// One tick at now_us with this tick's reading: complete (all parts arrived), valid (all
  /// parts say so). Time going backwards (a restarted time base) forgets the last reading.
  NavStatus update(hal::Micros now_us, bool complete, bool valid);

  /// The last update() was fresh: the condition for leaving failsafe.
  [[nodiscard]] bool fresh() const { return last_.health == NavHealth::kFresh; }
  [[nodiscard]] const NavStatus& status() const { return last_; }

 private:
  hal::Micros timeout_us_;
  hal::Micros last_fresh_us_ = 0;
  bool has_fresh_ = false;
  bool invalid_ = false;
  NavStatus last_{};
};

}  // namespace auv::node::inline AUV_CORE_VARIANT
