// E2E header: data id, CRC and counter of one frame.
#include "firmware/protocol/e2e.hpp"

#include <array>
#include <span>

#include "firmware/protocol/crc8.hpp"

namespace auv::protocol::e2e {

std::uint8_t compute_crc(const CanFrame& frame) {
  const std::uint16_t id = data_id(frame.id);
  const std::array<std::uint8_t, 2> id_bytes{static_cast<std::uint8_t>(id & 0xFFu),
                                             static_cast<std::uint8_t>(id >> 8)};
  const std::size_t dlc = frame.dlc < kMaxDlc ? frame.dlc : kMaxDlc;
  const std::size_t covered = dlc > 0 ? dlc - 1 : 0;
  std::uint8_t crc = crc8::update(0x00, id_bytes);
  crc = crc8::update(crc, std::span<const std::uint8_t>(frame.data).subspan(1, covered));
  return crc;
}

void protect(CanFrame& frame, std::uint8_t counter) {
  frame.data[1] =
      static_cast<std::uint8_t>((frame.data[1] & ~kCounterMask) | (counter & kCounterMask));
  frame.data[0] = compute_crc(frame);
}

}  // namespace auv::protocol::e2e
