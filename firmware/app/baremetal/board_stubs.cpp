// The CAN receive ring and SysTick as the 10 Hz control clock (Cortex-M4 system timer,
// ARMv7-M ARM B3.3).
#include "firmware/app/baremetal/board_stubs.hpp"

namespace auv::baremetal {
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
constexpr std::uint32_t kMaxReload = 0x00FFFFFFu;

SysTickRegisters& systick() {
  return *reinterpret_cast<SysTickRegisters*>(kSysTickAddress);
}

}  // namespace

std::optional<protocol::CanFrame> StubCan::receive() {
  const std::uint32_t tail = tail_;
  if (tail == head_) {
    return std::nullopt;
  }
  const protocol::CanFrame frame = rx_[tail % kRxCapacity];
  __asm volatile("dmb" ::: "memory");  // the slot is read before it is handed back
  tail_ = tail + 1u;
  return frame;
}

bool StubCan::on_receive_interrupt(const protocol::CanFrame& frame) {
  const std::uint32_t head = head_;
  if (head - tail_ >= kRxCapacity) {
    ++rx_overflows_;
    return false;
  }
  rx_[head % kRxCapacity] = frame;
  __asm volatile("dmb" ::: "memory");  // the slot is written before it is published
  head_ = head + 1u;
  return true;
}

void SysTickClock::start(std::uint32_t core_clock_hz, std::uint32_t rate_hz) {
  std::uint32_t reload = core_clock_hz / rate_hz - 1u;
  if (reload > kMaxReload) {
    reload = kMaxReload;  // slower than asked, never a wrapped (faster) rate
  }
  systick().load = reload;
  systick().val = 0u;
  systick().ctrl = kEnable | kTickInterrupt | kProcessorClock;
}

void SysTickClock::wait() {
  while (ticks_ == seen_) {
    __asm volatile("wfi");
  }
  seen_ = ticks_;
}

}  // namespace auv::baremetal
