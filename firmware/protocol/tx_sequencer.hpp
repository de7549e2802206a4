// Sender side: the open group of each stream this side sends (seal.hpp), its freshness value
// (freshness.hpp) and the tag: every frame encoded here joins its seal's group and carries
// the low 4 bits of the group's freshness value as its E2E counter; seal() closes the group
// with its seal (bits 4..15 of the value, the members, the tag under the bus key), sent
// after the stream's *_FRESHNESS frame when a sync or a request is due.
//
//   TxSequencer tx(key, store, Node::Sim);
//   send(tx.encode(NavPosition{...}).frame);  ... the other NAV frames ...
//   for (const CanFrame& f : tx.seal(ids::kNavSeal)) send(f);  // receivers act on it now
//
// A group holds one frame per member: encoding a member again before seal() puts the new
// frame in the group in place of the old one (receivers then drop the old one, unsealed).
// The reserve of each stream is written to the store before a value beyond it is used; a
// store that cannot be read or written stops the stream (seal() gives no frames and the
// group is dropped): a sender that may repeat a value sends nothing.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>

#include "firmware/crypto/cmac.hpp"
#include "firmware/protocol/codec.hpp"
#include "firmware/protocol/e2e.hpp"
#include "firmware/protocol/freshness.hpp"
#include "firmware/protocol/seal.hpp"
#include "firmware/protocol/table.hpp"
#include "hal/freshness_store.hpp"

namespace auv::protocol {

/// What seal() sends, in order: the stream's *_FRESHNESS frame when one is due, then the
/// seal; nothing when the stream is stopped.
struct SealFrames {
  std::array<CanFrame, 2> frames{};
  std::size_t count = 0;
  [[nodiscard]] const CanFrame* begin() const { return frames.data(); }
  [[nodiscard]] const CanFrame* end() const { return frames.data() + count; }
  [[nodiscard]] bool empty() const { return count == 0; }
  /// The seal itself. Contract: !empty().
  [[nodiscard]] const CanFrame& seal() const { return frames[count - 1]; }
};

class TxSequencer {
 public:
  /// Resumes the streams `self` sends from `store` (slot: the stream's number). Contract:
  /// key and store outlive the sequencer.
  TxSequencer(const crypto::CmacKey& key, hal::FreshnessStore& store, Node self);

  /// Encodes message with its group's counter and puts the frame in its seal's open group.
  template <WireMessage M>
  [[nodiscard]] Encoded encode(const M& message) {
    constexpr std::size_t index = message_index(M::kId);
    static_assert(!seal::is_seal(kMessages[index]), "seals are made by seal()");
    const Encoded encoded =
        protocol::encode(message, next_counter_of_seal(seal::kPlaces[index].seal_index));
    join_group(index, encoded.frame);
    return encoded;
  }

  /// Frames wait in the group of seal_id (encoded since its last seal()).
  [[nodiscard]] bool pending(std::uint16_t seal_id) const;
  /// The stream of seal_id has a sync or a request to send: seal() would send a group of
  /// the *_FRESHNESS frame alone.
  [[nodiscard]] bool freshness_due(std::uint16_t seal_id) const;

  /// The seal of the open group of seal_id, which it closes, after the stream's
  /// *_FRESHNESS frame when a sync or request is due. Contract: pending(seal_id) or
  /// freshness_due(seal_id).
  [[nodiscard]] SealFrames seal(std::uint16_t seal_id);

  /// The counter the next frame of id will carry: its group's (0 for ids not in the table).
  [[nodiscard]] std::uint8_t next_counter(std::uint32_t id) const {
    const std::size_t index = message_index(id);
    return index < kMessageCount ? next_counter_of_seal(seal::kPlaces[index].seal_index)
                                 : std::uint8_t{0};
  }

  /// A receiver of `stream` (a stream this side sends) asked to continue above `floor`
  /// (its *_FRESHNESS request, released by a seal): taken now when the stream's group is
  /// empty, else after its seal (its frames carry the counter of the value it takes).
  void raise(Stream stream, std::uint32_t floor);
  /// This side's receiver of the peer's `stream` asks it to continue above `floor`: sent
  /// as a *_FRESHNESS request in the next group that has no sync due.
  void ask(Stream stream, std::uint32_t floor);

  /// The freshness value the next group of `stream` takes (for tests and telemetry).
  [[nodiscard]] std::uint32_t next_value(Stream stream) const {
    return streams_[static_cast<std::size_t>(stream)].fresh.next();
  }
  /// Groups dropped because the stream was stopped (its store failed, or exhausted).
  [[nodiscard]] std::uint32_t groups_dropped() const { return groups_dropped_; }

 private:
  struct StreamState {
    freshness::SenderFreshness fresh;
    bool sends = false;                    ///< this side sends the stream
    std::optional<std::uint32_t> raise;    ///< a request taken after the open group's seal
    std::optional<std::uint32_t> request;  ///< this side asks the peer's stream
  };

  [[nodiscard]] std::uint8_t next_counter_of_seal(std::size_t seal_index) const;
  void join_group(std::size_t index, const CanFrame& frame);
  /// The stream's reserve stored when one is due; false: the stream cannot send.
  bool persist(std::size_t stream);
  /// The *_FRESHNESS frame this group carries, if one is due.
  std::optional<CanFrame> freshness_frame(std::size_t seal_index, std::size_t stream);

  const crypto::CmacKey& key_;
  hal::FreshnessStore& store_;
  std::array<StreamState, seal::kStreamCount> streams_{};
  std::array<CanFrame, kMessageCount> frame_{};         ///< a member's frame in its open group
  std::array<std::uint16_t, kMessageCount> members_{};  ///< a seal's open group (bit i: member i)
  std::uint32_t groups_dropped_ = 0;
};

}  // namespace auv::protocol
