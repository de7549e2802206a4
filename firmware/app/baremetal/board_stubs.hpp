// Board stand-ins for the flight image until a real board support package exists: a CAN
// controller that receives nothing and drops what it is given, and a 10 Hz tick from
// SysTick. Enough to link the whole receive -> step -> transmit path and measure it.
#pragma once

#include <cstdint>
#include <optional>

#include "firmware/protocol/can_frame.hpp"

namespace auv::baremetal {

class StubCan {
 public:
  /// The next received frame, if any (the stub never has one).
  [[nodiscard]] std::optional<protocol::CanFrame> receive() { return std::nullopt; }
  /// Queues a frame for transmission; false when the mailbox is full (never here).
  [[nodiscard]] bool transmit(const protocol::CanFrame& frame) {
    last_id_ = frame.id;
    ++sent_;
    return true;
  }
  [[nodiscard]] std::uint32_t sent() const { return sent_; }

 private:
  std::uint32_t last_id_ = 0;
  std::uint32_t sent_ = 0;
};

/// SysTick at the control rate; wait() sleeps until the next tick.
class SysTickClock {
 public:
  /// core_clock_hz / rate_hz must fit SysTick's 24-bit reload register.
  void start(std::uint32_t core_clock_hz, std::uint32_t rate_hz);
  void wait();
  void on_interrupt() { ticks_ = ticks_ + 1u; }  // only the SysTick handler writes it

 private:
  volatile std::uint32_t ticks_ = 0;
  std::uint32_t seen_ = 0;
};

}  // namespace auv::baremetal
