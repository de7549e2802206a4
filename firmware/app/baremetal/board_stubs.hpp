// Board stand-ins for the flight image until a real board support package exists: a CAN
// controller whose receive interrupt fills a fixed ring of frames (the MPS2 has no CAN:
// nothing raises it there) and whose transmit mailbox drops what it is given, and a 10 Hz
// tick from SysTick. Enough to link the whole receive -> step -> transmit path and size it.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>

#include "firmware/protocol/can_frame.hpp"

namespace auv::baremetal {

class StubCan {
 public:
  static constexpr std::size_t kRxCapacity = 32;  ///< frames between two ticks: NAV is 6

  /// The next received frame, if any. Main loop only.
  [[nodiscard]] std::optional<protocol::CanFrame> receive();
  /// The receive interrupt's half: false (frame lost, counted) when the ring is full.
  bool on_receive_interrupt(const protocol::CanFrame& frame);
  [[nodiscard]] std::uint32_t rx_overflows() const { return rx_overflows_; }
  /// Queues a frame for transmission; false when the mailbox is full (never here).
  [[nodiscard]] bool transmit(const protocol::CanFrame& frame) {
    last_id_ = frame.id;
    ++sent_;
    return true;
  }
  [[nodiscard]] std::uint32_t sent() const { return sent_; }

 private:
  // Single producer (interrupt) / single consumer (main loop): the interrupt only moves
  // head_, the main loop only tail_, each index written by one side.
  std::array<protocol::CanFrame, kRxCapacity> rx_{};
  volatile std::uint32_t head_ = 0;
  volatile std::uint32_t tail_ = 0;
  std::uint32_t rx_overflows_ = 0;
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
