// Sender side of the counter: one rolling E2E counter per message id, starting at 0.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "firmware/protocol/codec.hpp"
#include "firmware/protocol/e2e.hpp"
#include "firmware/protocol/table.hpp"

namespace auv::protocol {

class TxSequencer {
 public:
  /// Encodes message with its id's next counter and advances that counter.
  template <WireMessage M>
  [[nodiscard]] Encoded encode(const M& message) {
    constexpr std::size_t index = message_index(M::kId);
    const std::uint8_t counter = next_[index];
    next_[index] = static_cast<std::uint8_t>((counter + 1u) & e2e::kCounterMask);
    return protocol::encode(message, counter);
  }

  /// The counter the next frame of id will carry (0 for ids not in the table).
  [[nodiscard]] std::uint8_t next_counter(std::uint32_t id) const {
    const std::size_t index = message_index(id);
    return index < kMessageCount ? next_[index] : std::uint8_t{0};
  }

 private:
  std::array<std::uint8_t, kMessageCount> next_{};
};

}  // namespace auv::protocol
