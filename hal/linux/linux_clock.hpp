// CLOCK_MONOTONIC as the HAL clock: absolute-deadline sleeps with clock_nanosleep
// (TIMER_ABSTIME), so a late wake-up never shifts the deadlines after it.
#pragma once

#include "hal/clock.hpp"

namespace auv::hal {

/// CLOCK_MONOTONIC now [us]; the time base of LinuxClock and of SocketCanBus deadlines.
[[nodiscard]] Micros monotonic_now_us();

class LinuxClock final : public Clock {
 public:
  [[nodiscard]] Micros now_us() const override { return monotonic_now_us(); }
  /// Sleeps to the absolute deadline; a signal does not end the sleep early (EINTR resumes).
  void sleep_until(Micros deadline_us) override;
};

}  // namespace auv::hal
