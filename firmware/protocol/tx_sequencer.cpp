// Counters and open groups of a sender.
#include "firmware/protocol/tx_sequencer.hpp"

#include "firmware/protocol/signal_codec.hpp"

namespace auv::protocol {

void TxSequencer::join_group(std::size_t index, const CanFrame& frame) {
  const seal::Place place = seal::kPlaces[index];
  frame_[index] = frame;
  members_[place.seal_index] =
      static_cast<std::uint16_t>(members_[place.seal_index] | (1u << place.position));
}

bool TxSequencer::pending(std::uint16_t seal_id) const {
  const std::size_t index = message_index(seal_id);
  return index < kMessageCount && members_[index] != 0;
}

Encoded TxSequencer::seal(std::uint16_t seal_id) {
  const std::size_t index = message_index(seal_id);
  const Message& spec = kMessages[index];
  const std::uint16_t members = members_[index];
  const std::uint8_t counter = next_[index];
  next_[index] = static_cast<std::uint8_t>((counter + 1u) & e2e::kCounterMask);
  std::array<double, 2> values{static_cast<double>(members), 0.0};
  // The digest covers the seal's counter and members, not itself: pack once without it,
  // then with it. Table order is member order.
  std::uint32_t state = seal::digest_start(pack(spec, values, counter).frame);
  for (std::size_t i = 0; i < kMessageCount; ++i) {
    const seal::Place place = seal::kPlaces[i];
    if (i != index && place.seal_index == index && ((members >> place.position) & 1u) != 0) {
      state = seal::digest_add(state, frame_[i]);
    }
  }
  members_[index] = 0;
  values[1] = static_cast<double>(seal::digest_finish(state));
  return pack(spec, values, counter);
}

}  // namespace auv::protocol
