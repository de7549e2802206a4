// A monotonic clock with absolute-deadline sleeps: the time base of the node's tick.
//
// Back ends: hal/linux (CLOCK_MONOTONIC, clock_nanosleep TIMER_ABSTIME) and hal/loopback
// (a manual clock that tests and the in-process bench move by hand).
#pragma once

#include <cstdint>

namespace auv::hal {

/// Time and durations in microseconds ([us]); 63 bits last 292 000 years.
using Micros = std::int64_t;

class Clock {
 public:
  /// Monotonic time [us]; never goes backwards. Its epoch is the back end's.
  [[nodiscard]] virtual Micros now_us() const = 0;
  /// Returns at or after deadline_us (at once when it has passed). Absolute, so a late
  /// wake-up does not shift the following deadlines.
  virtual void sleep_until(Micros deadline_us) = 0;

 protected:
  Clock() = default;
  Clock(const Clock&) = default;
  Clock& operator=(const Clock&) = default;
  ~Clock() = default;
};

}  // namespace auv::hal
