// Linux SocketCAN back end of hal::CanBus: one CAN_RAW socket on one interface (vcan0 on a
// host, can0 on the vehicle).
//
// Non-blocking socket; receive() reads what is there and otherwise ppoll()s to the
// deadline (CLOCK_MONOTONIC, as LinuxClock). Kernel filters (CAN_RAW_FILTER) pass only the
// ids asked for; error frames (CAN_RAW_ERR_FILTER) are counted and tracked for bus-off,
// never delivered; SO_RXQ_OVFL reports frames the kernel dropped for a full socket queue.
// ENOBUFS / EAGAIN on send are kLater: the interface's transmit queue is full.
//
//   SocketCanBus bus;
//   if (const auto r = bus.open("vcan0"); !r.ok()) { report(describe(r.error), r.errno_value); }
#pragma once

#include <cstdint>
#include <span>

#include "hal/can_bus.hpp"

namespace auv::hal {

class SocketCanBus final : public CanBus {
 public:
  enum class OpenError : std::uint8_t {
    kNone = 0,
    kNameTooLong,      ///< the name does not fit IFNAMSIZ
    kNoSuchInterface,  ///< no network interface of that name
    kNoCanSupport,     ///< socket(PF_CAN) refused: the kernel has no CAN / can-raw module
    kSocket,           ///< socket(PF_CAN) failed otherwise
    kSocketOption,     ///< a setsockopt failed
    kBind,             ///< bind failed (not a CAN interface, or it is down)
    kAlreadyOpen,
  };
  struct [[nodiscard]] OpenResult {
    OpenError error = OpenError::kNone;
    int errno_value = 0;  ///< errno of the failing call (0 when none)
    [[nodiscard]] bool ok() const { return error == OpenError::kNone; }
  };

  SocketCanBus() = default;
  SocketCanBus(const SocketCanBus&) = delete;
  SocketCanBus& operator=(const SocketCanBus&) = delete;
  ~SocketCanBus();

  /// Opens and binds a CAN_RAW socket on the interface, with every 11-bit data frame
  /// accepted until set_filters() says otherwise.
  OpenResult open(const char* interface_name);
  void close();
  [[nodiscard]] bool is_open() const { return fd_ >= 0; }

  /// Without an open socket: kError.
  IoStatus send(const CanFrame& frame) override;
  IoStatus receive(CanFrame& frame, Micros deadline_us) override;
  IoStatus set_filters(std::span<const CanFilter> filters) override;
  [[nodiscard]] const CanBusCounters& counters() const override { return counters_; }

  /// What went wrong, in words, with the usual remedy.
  [[nodiscard]] static const char* describe(OpenError error);

 private:
  /// One non-blocking read. kOk: a data or foreign frame in frame; kLater: nothing queued.
  IoStatus read_one(CanFrame& frame);

  int fd_ = -1;
  CanBusCounters counters_{};
};

}  // namespace auv::hal
