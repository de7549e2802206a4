// The node's end of the mission transfer (docs/protocol.md, "Missions"): ISO-TP on its own
// two ids, below all control traffic; the messages of protocol/mission_wire.hpp. An upload
// is decoded, checked (mission_check.hpp) and, in IDLE, stored: the answer is an ack with
// the CRC-32 of the stored mission's encoding, re-encoded from what was stored, or the
// reason it was refused. A refused upload leaves the stored mission as it was. A read-back
// request is answered with the stored mission (or an ack saying there is none).
//
// The frames of the transfer bypass the E2E header (the PCI is byte 0); the message's own
// CRC-32 protects it, and the transfer's tag under the bus key authenticates it
// (protocol/transfer_auth.hpp): a request is taken only when its tag holds and its
// freshness value is above the last one taken (stored first); anything else gets no
// answer, only a count. Every answer carries a tag bound to its request. A key change
// (protocol/key_change_wire.hpp) brings the next bus key wrapped under the current one; in
// IDLE the link unwraps it, stores it (key_ring.hpp), answers under the old key and then
// uses the new one for everything (the seals too). Frames are sent
// as the bus takes them: what it refuses for a full queue waits in a small queue of the
// link's own for the next service().
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "firmware/core/variant.hpp"
#include "firmware/node/mission_check.hpp"
#include "firmware/node/node_real.hpp"
#include "firmware/protocol/isotp_receiver.hpp"
#include "firmware/protocol/isotp_sender.hpp"
#include "firmware/protocol/key_ring.hpp"
#include "firmware/protocol/messages.hpp"
#include "firmware/protocol/mission_wire.hpp"
#include "firmware/protocol/transfer_auth.hpp"
#include "hal/can_bus.hpp"
#include "hal/frame_queue.hpp"

namespace auv::node::inline AUV_CORE_VARIANT {

/// Operator to node, and node to operator (protocol/mission_wire.hpp).
inline constexpr std::uint32_t kMissionRxId = protocol::mission::kOperatorId;
inline constexpr std::uint32_t kMissionTxId = protocol::mission::kNodeId;

struct MissionLinkCounters {
  std::uint32_t messages = 0;  ///< ISO-TP messages received whole
  std::uint32_t missions_stored = 0;
  std::uint32_t missions_refused = 0;
  std::uint32_t transfers_dropped = 0;     ///< sequence error, timeout, overflow, interrupted
  std::uint32_t frames_ignored = 0;        ///< of the link's id but unusable (isotp_receiver.hpp)
  std::uint32_t answers_failed = 0;        ///< answers whose transfer did not complete
  std::uint32_t frames_dropped = 0;        ///< frames the bus refused with the queue full
  std::uint32_t requests_forged = 0;       ///< whole messages whose tag did not hold (no answer)
  std::uint32_t requests_stale = 0;        ///< genuine tags with a value taken before (no answer)
  std::uint32_t requests_unknown_key = 0;  ///< sealed under another key id (no answer)
  std::uint32_t keys_changed = 0;
  std::uint32_t keys_refused = 0;  ///< genuine key changes refused (answered with the reason)
  protocol::mission::MissionResult last_result = protocol::mission::MissionResult::kOk;
  std::uint8_t last_index = protocol::mission::kNoIndex;
};

/// NODE_HEALTH: the link's counters and the broken contracts, each modulo its field's width
/// (8 and 16 bits; the receiver takes differences, as with NODE_RX_*).
[[nodiscard]] protocol::NodeHealth health_report(const MissionLinkCounters& link,
                                                 std::uint32_t contract_violations);
/// NODE_AUTH: the refused requests, each modulo 65536.
[[nodiscard]] protocol::NodeAuth auth_report(const MissionLinkCounters& link);

/// What the node takes now: a new mission in IDLE and RUN (in RUN it is stored, and the
/// flown path changes only on CMD_PATH), a new key in IDLE only.
enum class MissionGate : std::uint8_t { kIdle, kRun, kClosed };

class MissionLink {
 public:
  /// Contract: keys and store outlive the link (the store's transfer slot is its own).
  MissionLink(hal::CanBus& bus, protocol::KeyRing& keys, hal::FreshnessStore& store);

  /// true when frame is the link's (on either of its ids), whatever became of it.
  bool on_frame(const protocol::CanFrame& frame, hal::Micros now_us, MissionGate gate);

  /// Timeouts, and the answer's frames as flow control and STmin allow. Call every tick
  /// and after every frame of the link.
  void service(hal::Micros now_us);

  [[nodiscard]] bool has_mission() const { return stored_size_ > 0; }
  /// The stored mission, read in place (valid while has_mission()).
  [[nodiscard]] const protocol::mission::MissionView& mission() const { return stored_; }
  [[nodiscard]] const MissionLinkCounters& counters() const { return counters_; }
  [[nodiscard]] const MissionLimits& limits() const { return limits_; }
  /// The corner radius the guidance rounds with (node parameter 7), for the check.
  void set_corner_radius(float radius_m) { limits_.corner_radius_m = real_of(radius_m); }

  /// Set after every stored mission; the node clears it once it has taken the mission.
  [[nodiscard]] bool mission_changed() const { return changed_; }
  void clear_mission_changed() { changed_ = false; }

 private:
  void on_message(std::span<const std::uint8_t> bytes, hal::Micros now_us, MissionGate gate);
  [[nodiscard]] protocol::mission::DecodeResult store_checked(
      const protocol::mission::MissionView& view);
  void count_result(const protocol::mission::DecodeResult& result);
  void change_key(std::span<const std::uint8_t> bytes, hal::Micros now_us, MissionGate gate);
  /// Sends head, then body, with the tag for the request of value `request_value_`.
  void answer(std::span<const std::uint8_t> head, std::span<const std::uint8_t> body,
              hal::Micros now_us);
  void answer_ack(protocol::mission::MissionResult result, std::uint8_t index, std::uint16_t id,
                  hal::Micros now_us);
  void send(const protocol::CanFrame& frame);

  hal::CanBus& bus_;
  protocol::KeyRing& keys_;
  protocol::mission::TransferFreshness freshness_;
  std::uint32_t request_value_ = 0;  ///< of the request being answered
  protocol::isotp::Receiver<protocol::mission::kMaxMissionBytes +
                            protocol::mission::kRequestTrailerBytes>
      rx_{};
  protocol::isotp::Sender<protocol::mission::kMaxReadBackBytes +
                          protocol::mission::kAnswerTrailerBytes>
      tx_{};
  hal::FrameQueue<4> queue_{};
  /// The stored mission is its upload's bytes (canonical: parse() refuses any other
  /// encoding), so the answer's CRC is of exactly what the node holds.
  std::array<std::uint8_t, protocol::mission::kMaxMissionBytes> stored_bytes_{};
  std::size_t stored_size_ = 0;
  protocol::mission::MissionView stored_{};
  MissionLimits limits_{};
  MissionLinkCounters counters_{};
  bool changed_ = false;
};

}  // namespace auv::node::inline AUV_CORE_VARIANT
