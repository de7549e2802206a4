// The node's transmit side: the NODE stream's freshness, its open group and tag
// (TxSequencer), and a small backlog for frames the bus could not take at once (SocketCAN
// ENOBUFS), so a full transmit queue delays a frame instead of losing it. Frames leave in
// the order given; seal() closes the group with its NODE_SEAL.
#pragma once

#include <cstddef>
#include <cstdint>

#include "firmware/core/variant.hpp"
#include "firmware/protocol/codec.hpp"
#include "firmware/protocol/tx_sequencer.hpp"
#include "hal/can_bus.hpp"
#include "hal/frame_queue.hpp"
#include "hal/freshness_store.hpp"

namespace auv::node::inline AUV_CORE_VARIANT {

struct [[nodiscard]] SendResult {
  /// kOk: sent. kLater: waiting in the backlog, goes with a later flush(). kError: dropped
  /// (backlog full, or the bus refused the frame); counted in dropped().
  hal::IoStatus status = hal::IoStatus::kOk;
  bool saturated = false;  ///< a value was limited to its signal's range when encoding
};

class FrameSender {
 public:
  /// Frames held back: more than a tick's worth, so one bad tick loses nothing (the largest
  /// group, NODE_SEAL's sixteen members, with its *_FRESHNESS and its seal: 18).
  static constexpr std::size_t kBacklogCapacity = protocol::seal::largest_group() + 4;

  /// Contract: key and store outlive the sender.
  FrameSender(hal::CanBus& bus, const crypto::CmacKey& key, hal::FreshnessStore& freshness)
      : bus_(bus), sequencer_(key, freshness, protocol::Node::Autopilot) {}

  template <protocol::WireMessage M>
  SendResult send(const M& message) {
    const protocol::Encoded encoded = sequencer_.encode(message);
    return {send_frame(encoded.frame), encoded.saturated()};
  }

  /// Sends NODE_SEAL for the frames sent since the last one, if there are any (after
  /// NODE_FRESHNESS when a sync or request is due). Receivers act on none of them before it.
  /// alone: also when only a sync or request is due (a group of NODE_FRESHNESS alone).
  void seal(bool alone = false);

  /// The stream's freshness: requests to take, and requests to make.
  [[nodiscard]] protocol::TxSequencer& sequencer() { return sequencer_; }

  /// Sends the backlog, oldest first, until the bus says kLater.
  void flush();

  [[nodiscard]] bool has_backlog() const { return !backlog_.empty(); }
  [[nodiscard]] std::uint32_t dropped() const { return dropped_; }

 private:
  hal::IoStatus send_frame(const protocol::CanFrame& frame);

  hal::CanBus& bus_;
  protocol::TxSequencer sequencer_;
  hal::FrameQueue<kBacklogCapacity> backlog_{};
  std::uint32_t dropped_ = 0;
};

}  // namespace auv::node::inline AUV_CORE_VARIANT
