// Navigation freshness.
#include "firmware/node/nav_watchdog.hpp"

namespace auv::node::inline AUV_CORE_VARIANT {

NavStatus NavWatchdog::update(hal::Micros now_us, bool complete, bool valid) {
  if (has_fresh_ && now_us < last_fresh_us_) {
    has_fresh_ = false;
  }
  if (complete) {
    invalid_ = !valid;
    if (valid) {
      last_fresh_us_ = now_us;
      has_fresh_ = true;
    }
  }
  NavStatus s;
  s.invalid = invalid_;
  s.stale = !has_fresh_ || now_us - last_fresh_us_ >= timeout_us_;
  if (complete && valid) {
    s.health = NavHealth::kFresh;
  } else if (s.invalid || s.stale) {
    s.health = NavHealth::kLost;
  } else {
    s.health = NavHealth::kHolding;
  }
  last_ = s;
  return s;
}

}  // namespace auv::node::inline AUV_CORE_VARIANT
