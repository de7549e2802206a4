// hal::Clock on the Cortex-M SysTick timer: a 1 kHz interrupt counts milliseconds, the
// timer's down-counter gives the microseconds in between; sleep_until() waits for
// interrupts (WFI), so the core sleeps between ticks.
#pragma once

#include <cstdint>

#include "hal/clock.hpp"

namespace auv::hal {

class SysTickClock final : public Clock {
 public:
  /// Starts SysTick at 1 kHz from the core clock (at least 1 MHz, at most 16.7 GHz).
  void start(std::uint32_t core_clock_hz);
  /// The SysTick interrupt's half.
  void on_interrupt() { milliseconds_ = milliseconds_ + 1u; }

  [[nodiscard]] Micros now_us() const override;
  void sleep_until(Micros deadline_us) override;

 private:
  volatile std::uint32_t milliseconds_ = 0;  ///< wraps after 49.7 days; widened below
  std::uint32_t cycles_per_us_ = 1;
  std::uint32_t reload_ = 0;
  // now_us() widens the 32-bit count; one call per 49 days keeps it right.
  mutable std::uint32_t last_ms_ = 0;
  mutable std::uint32_t wraps_ = 0;
};

}  // namespace auv::hal
