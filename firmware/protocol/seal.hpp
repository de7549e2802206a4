// Seals: the groups of the message table and the digest that binds a group to its seal.
//
// Every message names the seal that commits it (Message::sealed_by). A sender sends the
// frames of a group, then the group's seal: `members` says which members the group holds
// (bit i: the i-th member in ascending id), `digest` binds them: the CRC-32P4 of
//
//   the seal's data id (low byte first), the seal's bytes 1..3 (counter, members), then
//   for each member in the group, in ascending id: its data id (low byte first) and its
//   bytes 0..DLC-1 (E2E CRC and counter included).
//
// A receiver holds member frames until a seal whose digest some choice of them matches
// (rx_checker.hpp). A frame made up by a stranger, even with a correct E2E header, matches
// only with probability 2^-32, so it is never acted on. (One CRC over the group in a fixed
// order, not a xor of per-frame CRCs: CRCs are linear, and a xor of them lets two stale
// frames whose counters moved alike stand in for the new ones.) The reasons and the cost:
// docs/protocol.md.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "firmware/protocol/can_frame.hpp"
#include "firmware/protocol/table.hpp"

namespace auv::protocol::seal {

/// The members signal is 16 bits wide.
inline constexpr std::size_t kMaxMembers = 16;

[[nodiscard]] constexpr bool is_seal(const Message& m) {
  return m.sealed_by == kIsSeal;
}

/// Where a message sits in the groups: its seal's index in kMessages (its own for a seal)
/// and its position among the seal's members (0 for a seal).
struct Place {
  std::uint8_t seal_index = 0;
  std::uint8_t position = 0;
};

namespace detail {

constexpr std::array<Place, kMessageCount> make_places() {
  std::array<Place, kMessageCount> places{};
  for (std::size_t i = 0; i < kMessageCount; ++i) {
    const Message& m = kMessages[i];
    const std::size_t seal = is_seal(m) ? i : message_index(m.sealed_by);
    std::size_t position = 0;
    for (std::size_t j = 0; j < i && !is_seal(m); ++j) {
      position += kMessages[j].sealed_by == m.sealed_by ? 1u : 0u;
    }
    places[i] = {static_cast<std::uint8_t>(seal), static_cast<std::uint8_t>(position)};
  }
  return places;
}

}  // namespace detail

/// Place of every message, by its index in kMessages (table_checks.cpp proves the groups).
inline constexpr std::array<Place, kMessageCount> kPlaces = detail::make_places();

/// Members of the seal at seal_index.
[[nodiscard]] constexpr std::size_t member_count(std::size_t seal_index) {
  std::size_t count = 0;
  for (std::size_t i = 0; i < kMessageCount; ++i) {
    count += !is_seal(kMessages[i]) && kPlaces[i].seal_index == seal_index ? 1u : 0u;
  }
  return count;
}

/// Index in kMessages of the seal's member at position, or kMessageCount.
[[nodiscard]] constexpr std::size_t member_index(std::size_t seal_index, std::size_t position) {
  for (std::size_t i = 0; i < kMessageCount; ++i) {
    if (!is_seal(kMessages[i]) && kPlaces[i].seal_index == seal_index &&
        kPlaces[i].position == position) {
      return i;
    }
  }
  return kMessageCount;
}

/// The largest group any seal has.
[[nodiscard]] constexpr std::size_t largest_group() {
  std::size_t largest = 0;
  for (std::size_t i = 0; i < kMessageCount; ++i) {
    const std::size_t n = is_seal(kMessages[i]) ? member_count(i) : 0u;
    largest = n > largest ? n : largest;
  }
  return largest;
}

/// The digest's CRC register after the seal's own bytes. Contract: a seal's frame (DLC 8).
[[nodiscard]] std::uint32_t digest_start(const CanFrame& seal_frame);

/// The register after one more member frame. Contract: it passed check_integrity.
[[nodiscard]] std::uint32_t digest_add(std::uint32_t state, const CanFrame& member);

/// The digest of a register.
[[nodiscard]] std::uint32_t digest_finish(std::uint32_t state);

}  // namespace auv::protocol::seal
