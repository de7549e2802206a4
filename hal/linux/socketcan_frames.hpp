// Conversions between the protocol's CanFrame and the kernel's struct can_frame, decoding
// of error frames, and the kernel filter list: pure functions, testable without a bus.
#pragma once

#include <linux/can.h>

#include <cstddef>
#include <cstdint>
#include <span>

#include "hal/can_bus.hpp"

namespace auv::hal::socketcan {

/// Set in CanFrame::id for a frame that is not an 11-bit data frame (29-bit id or remote
/// request): above 0x7FF, so the receive checker counts it as an unknown id.
inline constexpr std::uint32_t kForeignIdFlag = 0x8000'0000u;

/// Our frame as the kernel's. false (out untouched): id above 0x7FF or DLC above 8.
[[nodiscard]] bool to_kernel(const CanFrame& in, can_frame& out);

enum class Received : std::uint8_t {
  kData,     ///< an 11-bit data frame, copied
  kForeign,  ///< a 29-bit or remote frame, copied with kForeignIdFlag in the id
  kError,    ///< an error frame (CAN_ERR_FLAG): see decode_error()
};

[[nodiscard]] Received from_kernel(const can_frame& in, CanFrame& out);

/// What an error frame reports, as far as the node cares.
struct ErrorEvent {
  bool bus_off = false;      ///< CAN_ERR_BUSOFF: the controller left the bus
  bool restarted = false;    ///< CAN_ERR_RESTARTED: it is back
  bool rx_overflow = false;  ///< controller RX buffer overflow: frames were lost
};

/// Contract: from_kernel(in) said kError.
[[nodiscard]] ErrorEvent decode_error(const can_frame& in);

/// The kernel's filters for ours, each also requiring an 11-bit data frame (the EFF and RTR
/// flags are in every mask). An empty list becomes one filter for every 11-bit data frame.
/// Returns how many were written; 0 when out cannot hold them (or more than kMaxCanFilters).
[[nodiscard]] std::size_t build_kernel_filters(std::span<const CanFilter> in,
                                               std::span<can_filter> out);

}  // namespace auv::hal::socketcan
