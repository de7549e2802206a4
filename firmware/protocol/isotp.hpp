// ISO 15765-2 (ISO-TP) on classic CAN with normal addressing: the protocol control
// information (PCI) in byte 0 of every frame, every frame padded to 8 bytes (the node checks
// DLCs; Linux's CAN_ISOTP sockets do the same with CAN_ISOTP_TX_PADDING and
// CAN_ISOTP_CHK_PAD_LEN). One message of up to 4095 bytes:
//
//   single frame       0x0L  d d d d d d d      L = 1..7 bytes
//   first frame        0x1H  LL  d d d d d d    length = H << 8 | LL, 8..4095
//   consecutive frame  0x2N  d d d d d d d      N = 1, 2, ... 15, 0, 1, ... (mod 16)
//   flow control       0x3S  BS  STmin          S: 0 continue, 1 wait, 2 overflow
//
// BS: consecutive frames before the next flow control (0 = all); STmin: the least gap
// between consecutive frames (0x00-0x7F ms, 0xF1-0xF9 100-900 us; reserved values count
// as 127 ms, as the standard says).
#pragma once

#include <cstddef>
#include <cstdint>

#include "firmware/protocol/can_frame.hpp"

namespace auv::protocol::isotp {

/// The largest message a classic first frame's 12-bit length can announce.
inline constexpr std::size_t kMaxMessageBytes = 4095;
inline constexpr std::size_t kSingleFrameMaxBytes = 7;
inline constexpr std::size_t kFirstFrameDataBytes = 6;
inline constexpr std::size_t kConsecutiveFrameDataBytes = 7;
/// What the unused bytes of a padded frame carry (Linux's default pad content).
inline constexpr std::uint8_t kPadding = 0xCC;

enum class FrameType : std::uint8_t {
  kSingle = 0,
  kFirst = 1,
  kConsecutive = 2,
  kFlowControl = 3,
  kOther = 4,  ///< PCI types 4..15: not ISO-TP on classic CAN
};

enum class FlowStatus : std::uint8_t {
  kContinue = 0,  ///< clear to send
  kWait = 1,
  kOverflow = 2,  ///< the message does not fit the receiver: the transfer is over
};

/// Per ISO 15765-2, in microseconds: how long a receiver waits for the next consecutive
/// frame (N_Cr) and a sender for a flow control (N_Bs); 1 s each by default.
inline constexpr std::uint32_t kDefaultTimeoutUs = 1'000'000;

[[nodiscard]] constexpr FrameType frame_type(const CanFrame& frame) {
  if (frame.dlc == 0) {
    return FrameType::kOther;
  }
  const auto type = static_cast<std::uint8_t>(frame.data[0] >> 4);
  return type <= 3 ? static_cast<FrameType>(type) : FrameType::kOther;
}

/// The least gap [us] that an STmin byte asks for.
[[nodiscard]] constexpr std::uint32_t st_min_us(std::uint8_t raw) {
  if (raw <= 0x7F) {
    return std::uint32_t{raw} * 1000u;
  }
  if (raw >= 0xF1 && raw <= 0xF9) {
    return std::uint32_t{raw - 0xF0u} * 100u;
  }
  return 127'000u;
}

/// A padded frame of id with byte 0 = pci, the rest kPadding.
[[nodiscard]] constexpr CanFrame padded_frame(std::uint32_t id, std::uint8_t pci) {
  CanFrame frame;
  frame.id = id;
  frame.dlc = kMaxDlc;
  for (std::uint8_t& byte : frame.data) {
    byte = kPadding;
  }
  frame.data[0] = pci;
  return frame;
}

[[nodiscard]] constexpr CanFrame flow_control_frame(std::uint32_t id, FlowStatus status,
                                                    std::uint8_t block_size,
                                                    std::uint8_t st_min_raw) {
  CanFrame frame = padded_frame(id, static_cast<std::uint8_t>(0x30u | std::uint8_t(status)));
  frame.data[1] = block_size;
  frame.data[2] = st_min_raw;
  return frame;
}

}  // namespace auv::protocol::isotp
