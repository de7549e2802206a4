// The tag of a group (seal.hpp).
#include "firmware/protocol/seal.hpp"

#include <span>

#include "firmware/protocol/e2e.hpp"

namespace auv::protocol::seal {
namespace {

void absorb_id(crypto::CmacStream& mac, std::uint32_t can_id) {
  const std::uint16_t id = e2e::data_id(can_id);
  const std::array<std::uint8_t, 2> id_bytes{static_cast<std::uint8_t>(id & 0xFFu),
                                             static_cast<std::uint8_t>(id >> 8)};
  mac.absorb(id_bytes);
}

}  // namespace

Digest::Digest(const crypto::CmacKey& key, std::uint32_t freshness, const CanFrame& seal_frame)
    : mac_(key) {
  const std::array<std::uint8_t, 4> value{
      static_cast<std::uint8_t>(freshness & 0xFFu), static_cast<std::uint8_t>(freshness >> 8),
      static_cast<std::uint8_t>(freshness >> 16), static_cast<std::uint8_t>(freshness >> 24)};
  mac_.absorb(value);
  absorb_id(mac_, seal_frame.id);
  mac_.absorb(std::span<const std::uint8_t>(seal_frame.data).subspan(1, 3));
}

void Digest::add(const CanFrame& member) {
  const std::size_t dlc = member.dlc < kMaxDlc ? member.dlc : kMaxDlc;
  absorb_id(mac_, member.id);
  mac_.absorb(std::span<const std::uint8_t>(member.data).first(dlc));
}

std::uint32_t Digest::tag() const {
  const crypto::AesBlock full = mac_.finish();
  return static_cast<std::uint32_t>(full[0]) | static_cast<std::uint32_t>(full[1]) << 8 |
         static_cast<std::uint32_t>(full[2]) << 16 | static_cast<std::uint32_t>(full[3]) << 24;
}

}  // namespace auv::protocol::seal
