// Freshness values of the authenticated seals (issue 13 part 2; docs/security.md,
// "Freshness"): per stream (a seal's group, from one sender) a 32-bit count of the groups
// sent, from 1, never repeated, even across a reboot of either side.
//
// A seal carries the low kSentBits bits (its E2E counter and 4 more); the receiver takes the
// smallest value above the last it accepted with those bits, at most kWindow ahead, and the
// tag over the group with that full value decides. What survives a reboot is persisted
// ahead of use, so that a power cut at any moment leaves a store from which no value is
// reused or accepted twice:
//   - a sender stores a reserve R before it sends a value >= R; after a boot it continues at
//     the stored R (at most kSenderReserve ahead of what it sent) with a sync;
//   - a receiver stores a floor F before it accepts a value >= F + kReceiverStride; after a
//     boot it takes everything below F + kReceiverStride as seen, and asks its sender, by a
//     request in its own outgoing group, to continue above that (request()).
// A sender sends a sync of its full value (a member of the group, covered by the tag) in its
// first group after a start, after a request and every kSyncEvery groups: that is how a
// receiver without history (a first boot, a new store), or one whose sender lost its store,
// learns where a stream stands.
//
// This is policy only: the caller reads and writes the store (hal/freshness_store.hpp) when
// due_write() says so, and the tags are seal.hpp's. No heap, no exceptions.
#pragma once

#include <cstdint>
#include <optional>

namespace auv::protocol::freshness {

/// Bits of the value a seal carries: its 4-bit E2E counter and 4 more (the seal's other 48
/// bits are its members and a 32-bit tag).
inline constexpr unsigned kSentBits = 8;
inline constexpr std::uint32_t kSentMask = (std::uint32_t{1} << kSentBits) - 1u;
/// How far ahead of the last accepted value a seal's value may be (half the sent range):
/// 128 lost groups, 12.8 s of a 10 Hz stream; beyond it a sync says where the stream is.
inline constexpr std::uint32_t kWindow = std::uint32_t{1} << (kSentBits - 1u);
/// How far ahead a sender's stored reserve runs: one write per 4,096 groups (6.8 minutes
/// of a 10 Hz stream, 211 a day), and the jump after a reboot.
inline constexpr std::uint32_t kSenderReserve = std::uint32_t{1} << 12;
/// How many values a receiver accepts between two writes of its floor.
inline constexpr std::uint32_t kReceiverStride = std::uint32_t{1} << 12;
/// A sender syncs its full value every this many groups (6.4 s of a 10 Hz stream), so a
/// receiver that lost the group after the sender's start, or more than the window, still
/// learns where it stands.
inline constexpr std::uint32_t kSyncEvery = 64;
/// The last value a stream may use: beyond it the sender stops (the key must be rotated,
/// docs/security.md). 13.6 years of a 10 Hz stream.
inline constexpr std::uint32_t kLastValue = 0xFFFFFFFFu - kSenderReserve;

/// The smallest value above `last` whose low kSentBits bits are `sent`, if it is at most
/// kWindow ahead and not beyond kLastValue.
[[nodiscard]] std::optional<std::uint32_t> rebuild(std::uint32_t last, std::uint32_t sent);

class SenderFreshness {
 public:
  /// After a boot: `stored` is the reserve the store holds (nullopt: nothing stored, a first
  /// boot: values from 1). Nothing is sent until the new reserve is written (due_write());
  /// the first group goes with a sync.
  void resume(std::optional<std::uint32_t> stored);
  /// The reserve to store before the next group may go out, if one is due.
  [[nodiscard]] std::optional<std::uint32_t> due_write() const;
  /// The store holds `reserve` now (what due_write() asked for).
  void written(std::uint32_t reserve);
  /// A value can be taken: resumed, no write due, not exhausted.
  [[nodiscard]] bool ready() const;
  /// The next group's value. Contract: ready().
  [[nodiscard]] std::uint32_t take();
  /// The value the next take() returns (for a sync).
  [[nodiscard]] std::uint32_t next() const { return next_; }
  /// A receiver asked to continue above `floor` (its request, in a verified group): the
  /// next value is at least floor + 1 and goes with a sync.
  void raise_above(std::uint32_t floor);
  /// The next group carries a sync of its full value: after a start or a request, and every
  /// kSyncEvery groups.
  [[nodiscard]] bool sync_due() const { return sync_due_ || next_ % kSyncEvery == 0; }
  void sync_sent() { sync_due_ = false; }
  /// Every value a stream may use is used: the key must be rotated.
  [[nodiscard]] bool exhausted() const { return next_ > kLastValue; }

 private:
  std::uint32_t next_ = 0;
  std::uint32_t reserve_ = 0;  ///< stored: every value sent is below it
  bool resumed_ = false;
  bool sync_due_ = false;
};

class ReceiverFreshness {
 public:
  /// After a boot: `stored` is the floor the store holds (nullopt: no history; values are
  /// then rebuilt from 0 until a sync says where the stream stands).
  void resume(std::optional<std::uint32_t> stored);
  /// The full value of a seal's sent bits (rebuild() from the last accepted).
  [[nodiscard]] std::optional<std::uint32_t> value_of(std::uint32_t sent) const;
  /// A sync's full value is usable: above the last accepted, with the seal's sent bits.
  [[nodiscard]] bool sync_usable(std::uint32_t value, std::uint32_t sent) const;
  /// The floor to store before `value` may be accepted, if one is due.
  [[nodiscard]] std::optional<std::uint32_t> due_write(std::uint32_t value) const;
  /// The store holds `floor` now.
  void written(std::uint32_t floor);
  /// A group with `value` was verified and is acted on. Contract: no write due for it.
  void accept(std::uint32_t value);
  [[nodiscard]] std::uint32_t last() const { return last_; }
  /// A seal of the stream was refused as stale (its value at or below the last accepted,
  /// beyond the window): the sender may have lost its store, or this side rebooted.
  void note_behind() { behind_ = true; }
  /// What to ask the sender for in this side's own outgoing group: to continue above this
  /// (from a boot with a stored floor, or after a stale seal, until a group is accepted).
  [[nodiscard]] std::optional<std::uint32_t> request() const;

 private:
  std::uint32_t last_ = 0;   ///< every value up to it counts as seen
  std::uint32_t floor_ = 0;  ///< stored: every value accepted is below floor_ + stride
  bool history_ = false;     ///< a floor was stored (else last_ is only a starting point)
  bool rebooted_ = false;    ///< resumed from a stored floor, nothing accepted since
  bool behind_ = false;
};

}  // namespace auv::protocol::freshness
