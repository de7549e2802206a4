// A classic CAN bus (11-bit ids, up to 8 data bytes) as the node and the bench see it.
//
// Shape after libcyphal's CAN media interface: non-blocking send, receive with an absolute
// deadline, kernel-style acceptance filters, and every return documented as ok / later /
// error; all error counters in one struct that the node turns into telemetry.
// Back ends: hal/linux (SocketCAN CAN_RAW) and hal/loopback (two in-memory endpoints).
//
// Why an interface (one virtual call per frame, about 20 per 100 ms tick) and not a
// link-time choice: one auv-fw binary takes --bus loopback|vcan0|can0 at run time, and
// the in-process bench puts its own back end in front of the node. A bare-metal image has
// exactly one implementation, which the compiler can devirtualise (the classes are final).
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include "firmware/protocol/can_frame.hpp"
#include "hal/clock.hpp"
#include "hal/io_status.hpp"

namespace auv::hal {

using protocol::CanFrame;

/// Acceptance filter, as the kernel's struct can_filter: a frame passes when
/// (frame.id & mask) == (id & mask). Only 11-bit data frames ever pass a filter.
struct CanFilter {
  std::uint32_t id = 0;
  std::uint32_t mask = 0;
};

/// Most filters a back end takes at once.
inline constexpr std::size_t kMaxCanFilters = 8;

[[nodiscard]] constexpr bool filter_accepts(const CanFilter& filter, std::uint32_t id) {
  return (id & filter.mask) == (filter.id & filter.mask);
}

/// Everything a back end counts, since it was opened. Counters wrap at 2^32.
struct CanBusCounters {
  std::uint32_t tx_frames = 0;       ///< frames the bus accepted for sending
  std::uint32_t tx_later = 0;        ///< sends refused for a full queue (kLater)
  std::uint32_t tx_errors = 0;       ///< sends that failed (kError)
  std::uint32_t rx_frames = 0;       ///< data frames receive() delivered
  std::uint32_t rx_errors = 0;       ///< receive failures (socket errors, short reads)
  std::uint32_t rx_overflows = 0;    ///< frames lost for want of room before receive()
  std::uint32_t error_frames = 0;    ///< controller error frames seen
  std::uint32_t bus_off_events = 0;  ///< times the controller went bus-off
  bool bus_off = false;              ///< bus-off now (until the controller restarts)
};

class CanBus {
 public:
  /// Queues one frame without waiting. kOk: on its way. kLater: the transmit queue is full
  /// (SocketCAN ENOBUFS/EAGAIN, loopback peer queue full); the frame was not taken.
  /// kError: id above 0x7FF, DLC above 8, or the interface failed.
  virtual IoStatus send(const CanFrame& frame) = 0;

  /// The next data frame that passed the filters, waiting at most until deadline_us on
  /// the back end's clock (a deadline in the past: no waiting). kOk: frame holds it.
  /// kLater: nothing arrived in time (or a signal cut the wait short). kError: the
  /// interface failed. Error frames never come out of here; they update counters().
  virtual IoStatus receive(CanFrame& frame, Micros deadline_us) = 0;

  /// Replaces the acceptance filters; an empty list accepts every frame. kError: more than
  /// kMaxCanFilters, or the back end refused them (the old filters stay).
  virtual IoStatus set_filters(std::span<const CanFilter> filters) = 0;

  [[nodiscard]] virtual const CanBusCounters& counters() const = 0;

 protected:
  CanBus() = default;
  CanBus(const CanBus&) = default;
  CanBus& operator=(const CanBus&) = default;
  ~CanBus() = default;
};

}  // namespace auv::hal
