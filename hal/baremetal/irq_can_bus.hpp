// hal::CanBus for a Cortex-M CAN controller: the receive interrupt puts accepted frames
// in a fixed ring (one producer: the interrupt; one consumer: the node), send() hands a
// frame to the controller's transmit mailbox. The register block is a stand-in with the
// layout of a bxCAN mailbox (STM32F4); a board support package replaces the two
// register accesses, nothing else.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "hal/can_bus.hpp"
#include "hal/clock.hpp"

namespace auv::hal {

class IrqCanBus final : public CanBus {
 public:
  /// Frames held between two receive() calls: a tick's NAV block and SYNC are 7.
  static constexpr std::size_t kRxCapacity = 32;

  explicit IrqCanBus(Clock& clock) : clock_(clock) {}

  IoStatus send(const CanFrame& frame) override;
  IoStatus receive(CanFrame& frame, Micros deadline_us) override;
  IoStatus set_filters(std::span<const CanFilter> filters) override;
  [[nodiscard]] const CanBusCounters& counters() const override { return counters_; }

  /// The receive interrupt's half: a frame the controller received.
  void on_receive_interrupt(const CanFrame& frame);

 private:
  [[nodiscard]] bool accepts(std::uint32_t id) const;

  Clock& clock_;
  std::array<CanFrame, kRxCapacity> rx_{};
  volatile std::uint32_t head_ = 0;  ///< written by the interrupt only
  volatile std::uint32_t tail_ = 0;  ///< written by receive() only
  std::array<CanFilter, kMaxCanFilters> filters_{};
  std::size_t filter_count_ = 0;
  CanBusCounters counters_{};
};

}  // namespace auv::hal
