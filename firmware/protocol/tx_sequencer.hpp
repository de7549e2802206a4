// Sender side: the open group of each seal (seal.hpp) and its rolling E2E counter, from 0:
// every frame encoded here joins its seal's group and carries the group's counter; seal()
// sends the seal with that counter too, closes the group and advances its counter.
//
//   TxSequencer tx;
//   send(tx.encode(NavPosition{...}).frame);  ... the other NAV frames ...
//   send(tx.seal(ids::kNavSeal).frame);       // receivers act on the group now
//
// A group holds one frame per member: encoding a member again before seal() puts the new
// frame in the group in place of the old one (receivers then drop the old one, unsealed).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "firmware/protocol/codec.hpp"
#include "firmware/protocol/e2e.hpp"
#include "firmware/protocol/seal.hpp"
#include "firmware/protocol/table.hpp"

namespace auv::protocol {

class TxSequencer {
 public:
  /// Encodes message with its group's counter and puts the frame in its seal's open group.
  template <WireMessage M>
  [[nodiscard]] Encoded encode(const M& message) {
    constexpr std::size_t index = message_index(M::kId);
    static_assert(!seal::is_seal(kMessages[index]), "seals are made by seal()");
    const Encoded encoded = protocol::encode(message, next_[seal::kPlaces[index].seal_index]);
    join_group(index, encoded.frame);
    return encoded;
  }

  /// Frames wait in the group of seal_id (encoded since its last seal()).
  [[nodiscard]] bool pending(std::uint16_t seal_id) const;

  /// The seal of the open group of seal_id, which it closes. Contract: pending(seal_id).
  [[nodiscard]] Encoded seal(std::uint16_t seal_id);

  /// The counter the next frame of id will carry: its group's (0 for ids not in the table).
  [[nodiscard]] std::uint8_t next_counter(std::uint32_t id) const {
    const std::size_t index = message_index(id);
    return index < kMessageCount ? next_[seal::kPlaces[index].seal_index] : std::uint8_t{0};
  }

 private:
  void join_group(std::size_t index, const CanFrame& frame);

  std::array<std::uint8_t, kMessageCount> next_{};      ///< per seal: its open group's counter
  std::array<CanFrame, kMessageCount> frame_{};         ///< a member's frame in its open group
  std::array<std::uint16_t, kMessageCount> members_{};  ///< a seal's open group (bit i: member i)
};

}  // namespace auv::protocol
