// Frame conversion and kernel filters for SocketCAN (linux/can.h).
#include "hal/linux/socketcan_frames.hpp"

#include <linux/can/error.h>

#include <algorithm>

namespace auv::hal::socketcan {

bool to_kernel(const CanFrame& in, can_frame& out) {
  if (in.id > protocol::kMaxStandardId || in.dlc > protocol::kMaxDlc) {
    return false;
  }
  out = can_frame{};
  out.can_id = in.id;  // no flags: an 11-bit data frame
  out.len = in.dlc;
  std::copy_n(in.data.begin(), in.dlc, out.data);
  return true;
}

Received from_kernel(const can_frame& in, CanFrame& out) {
  if ((in.can_id & CAN_ERR_FLAG) != 0) {
    return Received::kError;
  }
  out = CanFrame{};
  out.dlc = std::min<std::uint8_t>(in.len, protocol::kMaxDlc);
  std::copy_n(in.data, out.dlc, out.data.begin());
  if ((in.can_id & (CAN_EFF_FLAG | CAN_RTR_FLAG)) != 0) {
    out.id = (in.can_id & CAN_EFF_MASK) | kForeignIdFlag;
    return Received::kForeign;
  }
  out.id = in.can_id & CAN_SFF_MASK;
  return Received::kData;
}

ErrorEvent decode_error(const can_frame& in) {
  ErrorEvent e;
  e.bus_off = (in.can_id & CAN_ERR_BUSOFF) != 0;
  e.restarted = (in.can_id & CAN_ERR_RESTARTED) != 0;
  e.rx_overflow = (in.can_id & CAN_ERR_CRTL) != 0 && in.len > 1 &&
                  (in.data[1] & (CAN_ERR_CRTL_RX_OVERFLOW)) != 0;
  return e;
}

std::size_t build_kernel_filters(std::span<const CanFilter> in, std::span<can_filter> out) {
  constexpr canid_t kDataFrameOnly = CAN_EFF_FLAG | CAN_RTR_FLAG;
  if (in.empty()) {
    if (out.empty()) {
      return 0;
    }
    out[0] = can_filter{0, kDataFrameOnly};
    return 1;
  }
  if (in.size() > out.size() || in.size() > kMaxCanFilters) {
    return 0;
  }
  for (std::size_t i = 0; i < in.size(); ++i) {
    // Flags clear in can_id and set in can_mask: the frame's flags must be clear too.
    out[i].can_id = in[i].id & CAN_SFF_MASK;
    out[i].can_mask = (in[i].mask & CAN_SFF_MASK) | kDataFrameOnly;
  }
  return in.size();
}

}  // namespace auv::hal::socketcan
