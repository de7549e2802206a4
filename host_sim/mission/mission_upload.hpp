// The operator's end of the mission transfer (docs/protocol.md, "Missions"): a scenario's
// path as a mission on the wire, its upload to the node over ISO-TP and the read-back, on
// any hal::CanBus (the node in this process over the loopback bus, or auv-fw on SocketCAN).
// The ISO-TP is the firmware's own (firmware/protocol/isotp_*), run over CAN_RAW frames; the
// HIL test also uploads through the Linux kernel's CAN_ISOTP sockets (tests/hil). Every
// request is sealed under the bus key with the next value of the operator's transfer stream
// (protocol/transfer_auth.hpp; stored before it is used, one per attempt), and only an
// answer whose tag holds for that request is taken.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "firmware/core/guidance/path_segment.hpp"
#include "firmware/crypto/cmac.hpp"
#include "firmware/protocol/key_change_wire.hpp"
#include "firmware/protocol/mission_wire.hpp"
#include "hal/can_bus.hpp"
#include "hal/clock.hpp"
#include "hal/freshness_store.hpp"

namespace auv::sim {

/// The simulator's (the operator's) side of the bus authentication: the key, its freshness
/// store and the key's id (hal/linux/key_file.hpp; what transfer requests name).
struct BusCredentials {
  const crypto::CmacKey& key;
  hal::FreshnessStore& freshness;
  std::uint8_t key_id = 0;
};

struct WireMissionResult {
  std::string error;  ///< empty: mission holds the path
  protocol::mission::WireMission mission{};
};

/// The path (metres, radians) in the wire's units (cm, urad, rounded to the nearest), with
/// the speed [m/s] and deepest depth [m] the mission declares. Refused with a message when
/// the path has more segments than the wire carries or a value beyond its fields.
[[nodiscard]] WireMissionResult wire_mission(std::span<const core::guidance::PathSegment> path,
                                             double speed_mps, double max_depth_m,
                                             std::uint16_t id);

struct UploadResult {
  std::string error;  ///< empty: the node answered (ack holds its answer, accepted or not)
  protocol::mission::Ack ack{};
  int attempts = 0;
};

/// Uploads mission and waits for the node's ack, up to `attempts` times (a transfer that
/// times out or is dropped is sent again). The bus's filters are set to the node's answer
/// id for the duration (callers set their own again after).
[[nodiscard]] UploadResult upload_mission(hal::CanBus& bus, hal::Clock& clock,
                                          const BusCredentials& credentials,
                                          const protocol::mission::WireMission& mission,
                                          int attempts, hal::Micros timeout_us);

struct ReadBackResult {
  std::string error;                 ///< empty: the node answered
  bool stored = false;               ///< false: the node has no mission (its ack said so)
  std::vector<std::uint8_t> upload;  ///< the stored upload's bytes (after the 0x82)
};

/// Asks the node for its stored mission.
[[nodiscard]] ReadBackResult read_back_mission(hal::CanBus& bus, hal::Clock& clock,
                                               const BusCredentials& credentials, int attempts,
                                               hal::Micros timeout_us);

struct KeyChangeResult {
  std::string error;  ///< empty: the node answered (answer holds its answer)
  protocol::mission::KeyAnswer answer{};
};

/// Sends the node its next key (`next`, with id credentials.key_id + 1) wrapped under the
/// current one, and waits for its answer, sealed under the current key.
[[nodiscard]] KeyChangeResult change_key(hal::CanBus& bus, hal::Clock& clock,
                                         const BusCredentials& credentials,
                                         std::span<const std::uint8_t, 16> next, int attempts,
                                         hal::Micros timeout_us);

/// The upload's bytes of a mission (encode() into a vector).
[[nodiscard]] std::vector<std::uint8_t> upload_bytes(const protocol::mission::WireMission& mission);

/// A request (an upload's bytes, or the read-back's one byte) sealed under the key of id
/// `key_id` with `value` for the transfer: what goes on 0x600.
[[nodiscard]] std::vector<std::uint8_t> sealed_request(const crypto::CmacKey& key,
                                                       std::uint8_t key_id, std::uint32_t value,
                                                       std::span<const std::uint8_t> message);

/// The key change request for `next` under the current key `current` (its id + 1 named).
[[nodiscard]] std::vector<std::uint8_t> key_change_request(const crypto::CmacKey& current,
                                                           std::uint8_t current_id,
                                                           std::span<const std::uint8_t, 16> next);

}  // namespace auv::sim
