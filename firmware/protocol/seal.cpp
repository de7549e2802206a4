// The digest of a group.
#include "firmware/protocol/seal.hpp"

#include <span>

#include "firmware/protocol/crc32.hpp"
#include "firmware/protocol/e2e.hpp"

namespace auv::protocol::seal {
namespace {

std::uint32_t add(std::uint32_t state, std::uint32_t can_id, std::span<const std::uint8_t> bytes) {
  const std::uint16_t id = e2e::data_id(can_id);
  const std::array<std::uint8_t, 2> id_bytes{static_cast<std::uint8_t>(id & 0xFFu),
                                             static_cast<std::uint8_t>(id >> 8)};
  return crc32::update(crc32::update(state, id_bytes), bytes);
}

}  // namespace

std::uint32_t digest_start(const CanFrame& seal_frame) {
  return add(crc32::kInit, seal_frame.id,
             std::span<const std::uint8_t>(seal_frame.data).subspan(1, 3));
}

std::uint32_t digest_add(std::uint32_t state, const CanFrame& member) {
  const std::size_t dlc = member.dlc < kMaxDlc ? member.dlc : kMaxDlc;
  return add(state, member.id, std::span<const std::uint8_t>(member.data).first(dlc));
}

std::uint32_t digest_finish(std::uint32_t state) {
  return crc32::finish(state);
}

}  // namespace auv::protocol::seal
