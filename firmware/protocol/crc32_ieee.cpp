// CRC-32 (IEEE) a nibble at a time (crc32_reflected.hpp).
#include "firmware/protocol/crc32_ieee.hpp"

#include "firmware/protocol/crc32_reflected.hpp"

namespace auv::protocol::crc32_ieee {

std::uint32_t update(std::uint32_t state, std::span<const std::uint8_t> bytes) {
  return crc32_detail::update_nibblewise<kReflectedPolynomial>(state, bytes);
}

std::uint32_t of(std::span<const std::uint8_t> bytes) {
  return finish(update(kInit, bytes));
}

}  // namespace auv::protocol::crc32_ieee
