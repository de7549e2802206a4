// CRC-32P4 from a table built at compile time (crc32_reflected.hpp), in the size that suits
// the target:
// - a byte at a time, 256 entries (1 KB): every tick the seals' digests cover about 200
//   bytes on each side of the bus, and a receiver may try several choices of held frames;
//   on the host, where campaigns fly thousands of missions, the nibble table's second
//   lookup per byte was 4 % of a mission (callgrind, docs/campaigns.md "Speed");
// - a nibble at a time, 16 entries (64 bytes), on a Cortex-M node, where flash is the
//   budget (docs/embedded.md) and the tick has time to spare.
// Both give the same register (tests compare them on every build where both exist).
#include "firmware/protocol/crc32.hpp"

#include "firmware/protocol/crc32_reflected.hpp"

namespace auv::protocol::crc32 {

std::uint32_t update_bytewise(std::uint32_t state, std::span<const std::uint8_t> bytes) {
  return crc32_detail::update_bytewise<kReflectedPolynomial>(state, bytes);
}

std::uint32_t update_nibblewise(std::uint32_t state, std::span<const std::uint8_t> bytes) {
  return crc32_detail::update_nibblewise<kReflectedPolynomial>(state, bytes);
}

std::uint32_t update(std::uint32_t state, std::span<const std::uint8_t> bytes) {
#if defined(__ARM_ARCH_PROFILE) && __ARM_ARCH_PROFILE == 'M'
  return update_nibblewise(state, bytes);  // the unused byte-wise table is gc'd away
#else
  return update_bytewise(state, bytes);
#endif
}

std::uint32_t p4(std::span<const std::uint8_t> bytes) {
  return finish(update(kInit, bytes));
}

}  // namespace auv::protocol::crc32
