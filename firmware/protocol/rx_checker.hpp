// Receive side: the stateless frame checks, then the seals (seal.hpp) with their tags and
// freshness values (freshness.hpp), with one counter per outcome (they become the NODE_RX_*
// telemetry).
//
// Rule: nothing a stranger sends can be acted on or move what the receiver expects.
//   - Every frame of a group carries the low 4 bits of the group's freshness value as its
//     counter, the one its seal carries.
//   - A member frame (anything but a seal) that passes id, DLC, CRC and ranges, and is not
//     a copy of a frame already held, is held (kPending), up to kStageCapacity frames. When
//     a new one needs a place, the oldest frame whose counter its stream's next seals
//     cannot carry (the last group's, a stranger's) or that was held longer than
//     kKeptArrivals frames ago falls out first, else the oldest; the newest
//     kRecentArrivals go last (unsealed). Frames of a stream this side does not receive
//     (or whose store failed) are never held (kSkippedCounter).
//   - A seal's freshness value follows from the choice of held frames: for a group that
//     names its *_FRESHNESS member and a chosen sync, the sync's value (if above the last
//     accepted one, with the seal's 8 bits); else the smallest value above the last with
//     the 8 bits it carries, at most 128 ahead (freshness.hpp). No choice with a value:
//     kSkippedCounter (a replay, or a stream lost for longer; when the tag holds with a
//     value at or below the last, the sender is behind, and request() asks it to move on).
//     A seal in reach whose *_FRESHNESS member no held frame can be (none held, or only
//     syncs of other low bits than the seal's) lacks a member: kBadSeal, as for any other.
//   - A seal commits its group when a choice of held frames with its counter, one per
//     member it names, gives its tag under the bus key with the value it stands for. Each
//     member's frames are ranked newest first (rank 0: the newest; a genuine group's frames
//     go just before its seal, so what a stranger held earlier ranks after them, and each
//     frame it sends after them puts them one rank back), and the choices are tried in order
//     of the sum of their ranks: the newest of every member first, then every choice with
//     one frame a rank back, and so on (within a sum in lexicographic order of the ranks,
//     the *_FRESHNESS member's slowest, then the others in member order). The *_FRESHNESS
//     member's held frames (those with a value to try) are ranked and counted as any other
//     member's, so a stranger's sync after the genuine one costs one rank, not a whole
//     search of the other members. So k frames a stranger sends after a genuine group's cost
//     at most the choices whose ranks sum to k or less (k + 1 for one member; 1 + m for
//     k = 1 and m members with more than one frame), whatever it held before them. At most
//     kMaxChoices choices are tried (so a forged seal succeeds with a chance of at most
//     kMaxChoices x 2^-32); the first that gives the tag commits; none within them:
//     kBadSeal. Then those frames are released (committed(), in member order), every other
//     held frame of the group is dropped (unsealed), and the value becomes the stream's last
//     accepted one, its floor stored first when one is due.
// A frame that fails a check moves nothing; without the key no frame gets that far.
#pragma once

#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>

#include "firmware/crypto/cmac.hpp"
#include "firmware/protocol/can_frame.hpp"
#include "firmware/protocol/committed_frame.hpp"
#include "firmware/protocol/freshness.hpp"
#include "firmware/protocol/messages.hpp"
#include "firmware/protocol/seal.hpp"
#include "firmware/protocol/status.hpp"
#include "firmware/protocol/table.hpp"
#include "hal/freshness_store.hpp"

namespace auv::protocol {

struct RxCounters {
  std::uint32_t accepted = 0;          ///< frames released by a seal, and the seals themselves
  std::uint32_t unknown_id = 0;        ///< id not in the table
  std::uint32_t wrong_dlc = 0;         ///< length differs from the table's
  std::uint32_t bad_crc = 0;           ///< E2E CRC-8 mismatch
  std::uint32_t out_of_range = 0;      ///< a raw value outside its signal's range
  std::uint32_t repeated_counter = 0;  ///< a seal of the last accepted group, or a copy
  std::uint32_t skipped_counter = 0;   ///< seals whose freshness is stale or out of reach
  std::uint32_t unsealed = 0;          ///< held frames no seal vouched for, dropped
  std::uint32_t bad_seal = 0;          ///< seals whose tag matched no choice of held frames
  /// Of the bad seals, those whose tag held but whose floor could not be stored (so refused).
  std::uint32_t store_failed = 0;
  /// Tags computed for seals (one per choice of held frames tried): the work strangers'
  /// frames cause; at most kMaxChoices per seal, twice for a stale one. Wraps at 2^32.
  std::uint32_t tags_tried = 0;

  [[nodiscard]] std::uint32_t rejected() const {
    return unknown_id + wrong_dlc + bad_crc + out_of_range + repeated_counter + skipped_counter +
           unsealed + bad_seal;
  }
};

class RxChecker {
 public:
  /// Resumes the streams `self` receives from `store` (slot: the stream's number; a store
  /// that fails its checks stops the stream: nothing of it is accepted). Contract: key and
  /// store outlive the checker.
  RxChecker(const crypto::CmacKey& key, hal::FreshnessStore& store, Node self);

  /// Held member frames: a group and the next (the largest has 16 members, NODE_SEAL's, and
  /// a receiver sees it only when it is the simulator; the node's largest is NAV_SEAL's 9),
  /// plus room for strangers' frames that pass CRC and ranges while a group is on its way.
  static constexpr std::size_t kStageCapacity = 32;
  /// Held frames whose counter is up to this far ahead of the last accepted group's are
  /// kept before older ones when the stage is full (groups on their way)...
  static constexpr std::uint8_t kMaxSealGap = 3;
  /// ... while fewer than this many frames were held after them (a tick's group and a 20 %
  /// garbage load's frames are about 50).
  static constexpr std::uint32_t kKeptArrivals = 2 * kStageCapacity;
  /// The newest frames, as many as the largest group, fall out only when nothing older can.
  static constexpr std::uint32_t kRecentArrivals = seal::largest_group();
  /// Most choices of held frames tried for one seal; beyond them the seal is refused
  /// (kBadSeal). Only strangers' frames with a correct CRC, values in range and the
  /// group's very counter add choices (1 in 16 of them), and those held after the genuine
  /// frames are tried first (the sum of ranks, above). A member's candidates are not
  /// capped: the budget bounds the work, and the sum order reaches a member's deep ranks
  /// only after every choice of a smaller sum, so a cap of N would only refuse groups the
  /// budget still reaches (N look-alikes of one member after its genuine frame cost N + 1
  /// choices when the other members have none).
  static constexpr std::uint32_t kMaxChoices = 256;

  /// Checks one frame and counts the outcome. kOk: a seal committed its group, whose frames
  /// committed() now lists (decode<M> succeeds on each, without checking them again).
  /// kPending: a member frame is held.
  [[nodiscard]] RxStatus check(const CanFrame& frame);

  /// The frames the last check() released (empty unless it returned kOk), in member order.
  [[nodiscard]] std::span<const CommittedFrame> committed() const {
    return std::span<const CommittedFrame>(committed_).first(committed_count_);
  }

  [[nodiscard]] const RxCounters& counters() const { return counters_; }

  /// Member frames held now: every frame checked is accepted, rejected or held.
  [[nodiscard]] std::size_t held() const;

  /// Drops every held frame (they count as unsealed). The freshness values stay: what was
  /// accepted stays seen.
  void resynchronise();

  /// What to ask the sender of `stream` (a stream this side receives) for in this side's
  /// own outgoing group: to continue above this (after a boot, until a group is accepted).
  [[nodiscard]] std::optional<std::uint32_t> request(Stream stream) const;
  /// The last freshness value accepted on `stream` (0: none yet, and no history).
  [[nodiscard]] std::uint32_t last_value(Stream stream) const {
    return streams_[static_cast<std::size_t>(stream)].fresh.last();
  }

 private:
  struct StreamState {
    freshness::ReceiverFreshness fresh;
    bool receives = false;  ///< this side receives the stream
    bool usable = false;    ///< its store could be read (or held nothing yet)
  };
  struct Held {
    CanFrame frame{};
    std::uint32_t arrival = 0;  ///< order held (wraps; compared by difference)
    std::uint8_t message = 0;
  };
  /// kFound: a choice gives the tag; kNone: none does; kExhausted: the budget ran out first.
  enum class Match : std::uint8_t { kNone, kFound, kExhausted };

  // Which slots of held_ hold a frame: one bit each, so the loops visit only those.
  static_assert(kStageCapacity <= 32, "used_ has one bit per slot");
  static constexpr std::uint32_t kAllSlots =
      kStageCapacity == 32 ? 0xFFFFFFFFu : (std::uint32_t{1} << kStageCapacity) - 1u;
  [[nodiscard]] static constexpr std::uint32_t slot_bit(std::size_t s) {
    return std::uint32_t{1} << s;
  }
  /// The lowest slot whose bit is set. Contract: mask != 0.
  [[nodiscard]] static std::size_t lowest_slot(std::uint32_t mask) {
    return static_cast<std::size_t>(std::countr_zero(mask));
  }
  [[nodiscard]] bool is_used(std::size_t s) const { return (used_ & slot_bit(s)) != 0; }

  RxStatus hold(std::size_t message, const CanFrame& frame);
  /// The slot a new frame takes (see the rule above).
  [[nodiscard]] std::size_t free_slot() const;
  /// The next seals of the frame's established group may carry its counter.
  [[nodiscard]] bool in_window(const Held& h) const;
  /// The stream of the seal of a held frame's message.
  [[nodiscard]] const StreamState& stream_of_message(std::size_t message) const;
  /// What a seal frame says.
  struct SealFields {
    std::uint32_t sent = 0;  ///< the freshness value's low 8 bits
    std::uint16_t members = 0;
    std::uint32_t tag = 0;
    std::uint8_t counter = 0;
  };
  /// The outcome of trying a seal against the held frames.
  struct ValueTrial {
    bool tried = false;  ///< some choice had a value to try
    Match match = Match::kNone;
    std::uint32_t value = 0;  ///< of the match
  };
  RxStatus check_seal(std::size_t seal, const CanFrame& frame);
  /// The choices of held frames for the seal, each with the value it stands for: plain
  /// (none: the seal is out of reach) unless the chosen *_FRESHNESS frame is a sync that
  /// sync_usable(value) takes; at most kMaxChoices of them. On a match chosen_ holds it.
  template <class SyncUsable>
  ValueTrial match_seal(std::size_t seal, const CanFrame& seal_frame, const SealFields& fields,
                        std::optional<std::uint32_t> plain, SyncUsable sync_usable);
  /// The first choice of the held frames in `candidates` (one per member the seal names)
  /// that gives the seal's tag, in order of the sum of their newness ranks (the rule above),
  /// in chosen_ and its value in `value`: values[slot] of the frame chosen for the member at
  /// `fresh_position` (seal::kMaxMembers: none; then `plain`). Each choice tried takes one
  /// from `budget`.
  Match find_group(const CanFrame& seal_frame, const SealFields& fields, std::uint32_t candidates,
                   const std::array<std::uint32_t, kStageCapacity>& values,
                   std::size_t fresh_position, std::uint32_t plain, std::uint32_t& budget,
                   std::uint32_t& value);
  /// Orders held slots by arrival, the newest first.
  void newest_first(std::span<std::uint8_t> slots) const;
  /// A seal whose value is out of reach verifies with a value at or below the last one.
  bool stale_but_genuine(std::size_t seal, const CanFrame& frame, const SealFields& fields);
  void commit(std::size_t seal, std::uint16_t members);
  void count(RxStatus status);

  const crypto::CmacKey& key_;
  hal::FreshnessStore& store_;
  std::array<StreamState, seal::kStreamCount> streams_{};
  std::array<Held, kStageCapacity> held_{};
  std::uint32_t used_ = 0;  ///< bit s: held_[s] holds a frame
  std::uint32_t arrivals_ = 0;
  std::array<std::uint8_t, seal::kMaxMembers> chosen_{};  ///< slot per member position
  std::array<CommittedFrame, seal::largest_group()> committed_{};
  std::size_t committed_count_ = 0;
  RxCounters counters_{};
};

/// The counts for the NODE_RX_* messages: each modulo 65536.
struct RxReport {
  NodeRxErrors errors;
  NodeRxContent content;
  NodeRxSequence sequence;
};

[[nodiscard]] constexpr RxReport rx_report(const RxCounters& c) {
  const auto wrap = [](std::uint32_t n) { return static_cast<std::uint16_t>(n & 0xFFFFu); };
  RxReport r{};
  r.errors.unknown_id = wrap(c.unknown_id);
  r.errors.wrong_dlc = wrap(c.wrong_dlc);
  r.errors.bad_crc = wrap(c.bad_crc);
  r.content.out_of_range = wrap(c.out_of_range);
  r.content.unsealed = wrap(c.unsealed);
  r.content.bad_seal = wrap(c.bad_seal);
  r.sequence.repeated_counter = wrap(c.repeated_counter);
  r.sequence.skipped_counter = wrap(c.skipped_counter);
  r.sequence.accepted = wrap(c.accepted);
  return r;
}

}  // namespace auv::protocol
