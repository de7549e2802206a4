// Seals: the groups of the message table and the tag that binds a group to its seal.
//
// Every message names the seal that commits it (Message::sealed_by); each seal's groups are
// one stream (Stream) from one sender, numbered by a 32-bit freshness value (freshness.hpp)
// whose bits 0..3 every frame of the group carries as its E2E counter and whose bits 4..7
// the seal carries. A sender sends the frames of a group, then the group's seal: `members`
// says which members the group holds (bit i: the i-th member in ascending id), `tag` binds
// them: the first 4 bytes of the AES-128-CMAC, under the bus key, of
//
//   the full freshness value (4 bytes, low first), the seal's data id (low byte first), the
//   seal's bytes 1..3 (counter, freshness bits, members), then for each member in the group,
//   in ascending id: its data id (low byte first) and its bytes 0..DLC-1 (E2E CRC and
//   counter included).
//
// A receiver holds member frames until a seal whose tag some choice of them matches
// (rx_checker.hpp). Without the key a stranger's seal matches a choice of held frames with
// probability 2^-32, 2^-24 with the 256 choices a receiver tries at most; a recording played back
// carries a freshness value the receiver has seen, and the tag over the value it rebuilds instead
// fails. The reasons and the cost: docs/protocol.md and docs/security.md.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "firmware/crypto/cmac.hpp"
#include "firmware/protocol/can_frame.hpp"
#include "firmware/protocol/layout.hpp"
#include "firmware/protocol/table.hpp"

namespace auv::protocol::seal {

/// The members signal is 16 bits wide.
inline constexpr std::size_t kMaxMembers = 16;

[[nodiscard]] constexpr bool is_seal(const Message& m) {
  return m.sealed_by == kIsSeal;
}
[[nodiscard]] constexpr bool is_seal(const MessageLayout& m) {
  return m.sealed_by == kIsSeal;
}

// What follows reads the layouts and ids, not the descriptions, where it may run at run
// time (layout.hpp).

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
    count += !is_seal(kLayouts[i]) && kPlaces[i].seal_index == seal_index ? 1u : 0u;
  }
  return count;
}

/// Index in kMessages of the seal's member at position, or kMessageCount.
[[nodiscard]] constexpr std::size_t member_index(std::size_t seal_index, std::size_t position) {
  for (std::size_t i = 0; i < kMessageCount; ++i) {
    if (!is_seal(kLayouts[i]) && kPlaces[i].seal_index == seal_index &&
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

/// The seal of each stream, in Stream's order (table_checks.cpp holds it to the table).
inline constexpr std::array<std::uint16_t, 3> kStreamSeals = [] {
  std::array<std::uint16_t, 3> seals{};
  std::size_t n = 0;
  for (const Message& m : kMessages) {
    if (is_seal(m) && n < seals.size()) {
      seals[n++] = m.id;
    }
  }
  return seals;
}();
inline constexpr std::size_t kStreamCount = kStreamSeals.size();

/// The stream of the seal at seal_index, as an index into kStreamSeals (kStreamCount: none).
[[nodiscard]] constexpr std::size_t stream_of(std::size_t seal_index) {
  for (std::size_t k = 0; k < kStreamCount; ++k) {
    if (kMessageIds[seal_index] == kStreamSeals[k]) {
      return k;
    }
  }
  return kStreamCount;
}

namespace detail {

/// Index in kMessages of the seal's *_FRESHNESS member (the member whose signals are the
/// freshness layout), or kMessageCount; from the names, at compile time.
constexpr std::size_t find_freshness_member(std::size_t seal_index) {
  for (std::size_t i = 0; i < kMessageCount; ++i) {
    const Message& m = kMessages[i];
    if (!is_seal(m) && kPlaces[i].seal_index == seal_index && m.signals.size() == 3 &&
        m.signals[0].name == "kind" && m.signals[2].name == "value") {
      return i;
    }
  }
  return kMessageCount;
}

static_assert(kMessageCount < 256, "message indices are kept in 8 bits");
inline constexpr std::array<std::uint8_t, kMessageCount> kFreshnessMembers = [] {
  std::array<std::uint8_t, kMessageCount> out{};
  for (std::size_t i = 0; i < kMessageCount; ++i) {
    out[i] = static_cast<std::uint8_t>(find_freshness_member(i));
  }
  return out;
}();

}  // namespace detail

/// Index in kMessages of the seal's *_FRESHNESS member (the member whose signals are the
/// freshness layout), or kMessageCount.
[[nodiscard]] constexpr std::size_t freshness_member(std::size_t seal_index) {
  return seal_index < kMessageCount ? detail::kFreshnessMembers[seal_index] : kMessageCount;
}

/// The tag of a group, built as its frames come (a value: a receiver keeps one per member
/// position and recomputes from the first member a choice changes).
class Digest {
 public:
  Digest() = default;  ///< a place in an array: assigned a started digest before use
  /// Starts with the freshness value and the seal's own bytes. Contract: a seal's frame.
  Digest(const crypto::CmacKey& key, std::uint32_t freshness, const CanFrame& seal_frame);
  /// One more member frame. Contract: it passed check_integrity.
  void add(const CanFrame& member);
  /// The 32-bit tag of what was added: the CMAC's first 4 bytes, in wire order.
  [[nodiscard]] std::uint32_t tag() const;

 private:
  crypto::CmacStream mac_;
};

}  // namespace auv::protocol::seal
