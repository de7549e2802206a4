// SysTick registers: ARMv7-M Architecture Reference Manual, B3.3.
#include "hal/baremetal/systick_clock.hpp"

namespace auv::hal {
namespace {

struct SysTickRegisters {
  volatile std::uint32_t ctrl;
  volatile std::uint32_t load;
  volatile std::uint32_t val;
  volatile std::uint32_t calib;
};
constexpr std::uintptr_t kSysTickAddress = 0xE000E010u;
constexpr std::uint32_t kEnable = 1u << 0;
constexpr std::uint32_t kTickInterrupt = 1u << 1;
constexpr std::uint32_t kProcessorClock = 1u << 2;

SysTickRegisters& systick() {
  return *reinterpret_cast<SysTickRegisters*>(kSysTickAddress);
}

}  // namespace

void SysTickClock::start(std::uint32_t core_clock_hz) {
  cycles_per_us_ = core_clock_hz / 1'000'000u;
  reload_ = core_clock_hz / 1000u - 1u;
  systick().load = reload_;
  systick().val = 0u;
  systick().ctrl = kEnable | kTickInterrupt | kProcessorClock;
}

Micros SysTickClock::now_us() const {
  // Read the count on both sides of the timer value: equal counts mean the value belongs
  // to that millisecond (the interrupt did not run in between).
  std::uint32_t ms = 0;
  std::uint32_t elapsed_cycles = 0;
  do {
    ms = milliseconds_;
    elapsed_cycles = reload_ - systick().val;
  } while (ms != milliseconds_);
  if (ms < last_ms_) {
    ++wraps_;
  }
  last_ms_ = ms;
  const std::int64_t total_ms = (static_cast<std::int64_t>(wraps_) << 32) + ms;
  return total_ms * 1000 + static_cast<Micros>(elapsed_cycles / cycles_per_us_);
}

void SysTickClock::sleep_until(Micros deadline_us) {
  while (now_us() < deadline_us) {
    __asm volatile("wfi");  // the next SysTick (1 ms) or any other interrupt wakes us
  }
}

}  // namespace auv::hal
