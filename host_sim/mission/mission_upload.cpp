// The operator's end of the mission transfer.
#include "host_sim/mission/mission_upload.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>

#include "firmware/node/mission_link.hpp"
#include "firmware/protocol/isotp_receiver.hpp"
#include "firmware/protocol/isotp_sender.hpp"
#include "firmware/protocol/transfer_auth.hpp"

namespace auv::sim {
namespace {

namespace m = protocol::mission;
namespace g = core::guidance;
namespace isotp = protocol::isotp;

/// value * scale rounded, when it fits an int32 (else false).
bool to_int(double value, double scale, std::int32_t& out) {
  const double v = std::round(value * scale);
  if (!std::isfinite(v) || v < double(std::numeric_limits<std::int32_t>::min()) ||
      v > double(std::numeric_limits<std::int32_t>::max())) {
    return false;
  }
  out = static_cast<std::int32_t>(v);
  return true;
}

bool to_uint(double value, double scale, std::uint32_t& out) {
  const double v = std::round(value * scale);
  if (!std::isfinite(v) || v < 0.0 || v > double(std::numeric_limits<std::uint32_t>::max())) {
    return false;
  }
  out = static_cast<std::uint32_t>(v);
  return true;
}

bool to_wire(const g::PathSegment& p, m::WireSegment& s) {
  s = m::WireSegment{};
  if (p.kind == g::SegmentKind::kLine) {
    s.kind = m::SegmentKind::kLine;
    return to_int(p.line.start.north_m, 100, s.north0_cm) &&
           to_int(p.line.start.east_m, 100, s.east0_cm) &&
           to_int(p.line.start.down_m, 100, s.down0_cm) &&
           to_int(p.line.end.north_m, 100, s.north1_cm) &&
           to_int(p.line.end.east_m, 100, s.east1_cm) && to_int(p.line.end.down_m, 100, s.down1_cm);
  }
  const g::ArcGeometry& a = p.arc;
  s.kind = a.direction == g::TurnDirection::kClockwise ? m::SegmentKind::kArcClockwise
                                                       : m::SegmentKind::kArcCounterClockwise;
  return to_int(a.centre_north_m, 100, s.centre_north_cm) &&
         to_int(a.centre_east_m, 100, s.centre_east_cm) && to_uint(a.radius_m, 100, s.radius_cm) &&
         to_int(a.start_bearing_rad, 1e6, s.start_bearing_urad) &&
         to_uint(a.sweep_rad, 1e6, s.sweep_urad) && to_int(a.start_depth_m, 100, s.start_down_cm) &&
         to_int(a.depth_change_per_turn_m, 100, s.down_per_turn_cm);
}

isotp::SenderConfig operator_sender() {
  isotp::SenderConfig c;
  c.tx_id = node::kMissionRxId;
  c.rx_id = node::kMissionTxId;
  return c;
}

isotp::ReceiverConfig operator_receiver() {
  isotp::ReceiverConfig c;
  c.rx_id = node::kMissionTxId;
  c.tx_id = node::kMissionRxId;
  // Blocks of 4: the node sends an answer from its frame handler, and between two flow
  // controls it has only its 4-frame queue for what the bus cannot take at once.
  c.block_size = 4;
  return c;
}

void send_frame(hal::CanBus& bus, hal::Clock& clock, const hal::CanFrame& frame) {
  for (int i = 0; i < 100 && bus.send(frame) == hal::IoStatus::kLater; ++i) {
    clock.sleep_until(clock.now_us() + 200);
  }
}

/// One request out, sealed with the transfer stream's next value, and the node's answer
/// back (without its tag); empty when no genuine answer came within timeout_us.
std::vector<std::uint8_t> exchange(hal::CanBus& bus, hal::Clock& clock,
                                   const BusCredentials& credentials,
                                   std::span<const std::uint8_t> message, hal::Micros timeout_us) {
  const crypto::CmacKey& key = credentials.key;
  const std::optional<std::uint32_t> value = m::next_transfer_value(credentials.freshness);
  if (!value) {
    return {};  // the store failed: a value must never be used twice
  }
  const std::vector<std::uint8_t> sealed = sealed_request(key, credentials.key_id, *value, message);
  // On the stack (4 KB): campaigns upload from several threads at once.
  isotp::Sender<m::kMaxMissionBytes + m::kRequestTrailerBytes> tx;
  isotp::Receiver<m::kMaxReadBackBytes + m::kAnswerTrailerBytes> rx;
  (void)tx.configure(operator_sender());
  (void)rx.configure(operator_receiver());
  const auto now = [&clock] { return static_cast<std::uint64_t>(clock.now_us()); };
  if (tx.start(sealed, now()) != isotp::TxError::kNone) {
    return {};
  }
  const hal::Micros deadline_us = clock.now_us() + timeout_us;
  bool sending = true;
  while (clock.now_us() <= deadline_us) {
    hal::CanFrame f;
    while (sending) {
      const isotp::TxStep step = tx.next(now(), f);
      if (step == isotp::TxStep::kFrame) {
        send_frame(bus, clock, f);
        continue;
      }
      if (step == isotp::TxStep::kFailed) {
        return {};
      }
      sending = step != isotp::TxStep::kDone && step != isotp::TxStep::kIdle;
      break;
    }
    // Wait for the node until the next frame may go (STmin), at most a millisecond.
    const hal::Micros wake_us = std::min(deadline_us, clock.now_us() + 1000);
    if (bus.receive(f, wake_us) != hal::IoStatus::kOk) {
      if (clock.now_us() < wake_us) {
        clock.sleep_until(wake_us);  // a bus that does not wait (the node in this process)
      }
      continue;
    }
    tx.on_frame(f, now());
    const isotp::RxResult r = rx.on_frame(f, now());
    if (r.send_flow_control) {
      send_frame(bus, clock, r.flow_control);
    }
    if (r.outcome == isotp::RxOutcome::kComplete) {
      if (const auto answer = m::open_answer(key, *value, rx.message())) {
        return {answer->begin(), answer->end()};
      }
      // Not the node's answer to this request (a stranger's, or one to an earlier one):
      // wait on for the genuine one.
    }
  }
  return {};
}

constexpr std::array<hal::CanFilter, 1> kAnswerFilter{{{node::kMissionTxId, 0x7FF}}};

}  // namespace

std::vector<std::uint8_t> upload_bytes(const m::WireMission& mission) {
  std::vector<std::uint8_t> bytes(m::kMaxMissionBytes);
  bytes.resize(m::encode(mission, bytes));
  return bytes;
}

std::vector<std::uint8_t> sealed_request(const crypto::CmacKey& key, std::uint8_t key_id,
                                         std::uint32_t value,
                                         std::span<const std::uint8_t> message) {
  std::vector<std::uint8_t> bytes(message.begin(), message.end());
  bytes.resize(message.size() + m::kRequestTrailerBytes);
  bytes.resize(m::seal_request(key, key_id, value, bytes, message.size()));
  return bytes;
}

std::vector<std::uint8_t> key_change_request(const crypto::CmacKey& current,
                                             std::uint8_t current_id,
                                             std::span<const std::uint8_t, 16> next) {
  m::KeyChangeRequest request;
  request.new_id = static_cast<std::uint8_t>(current_id + 1u);
  if (crypto::aes_key_wrap(current.cipher(), next, request.wrapped) != crypto::KeyWrapStatus::kOk) {
    return {};
  }
  const auto bytes = m::encode_key_change(request);
  return {bytes.begin(), bytes.end()};
}

WireMissionResult wire_mission(std::span<const g::PathSegment> path, double speed_mps,
                               double max_depth_m, std::uint16_t id) {
  WireMissionResult r;
  if (path.empty() || path.size() > m::kMaxSegments) {
    r.error = "a mission has 1 to " + std::to_string(m::kMaxSegments) + " segments, the path has " +
              std::to_string(path.size());
    return r;
  }
  const double speed_mmps = std::round(speed_mps * 1000.0);
  const double depth_cm = std::round(max_depth_m * 100.0);
  if (!(speed_mmps >= 0.0 && speed_mmps <= 65535.0) || !(depth_cm >= 0.0 && depth_cm <= 65535.0)) {
    r.error = "the mission's speed or depth limit is beyond its 16-bit field";
    return r;
  }
  r.mission.id = id;
  r.mission.speed_mmps = static_cast<std::uint16_t>(speed_mmps);
  r.mission.max_depth_cm = static_cast<std::uint16_t>(depth_cm);
  for (const g::PathSegment& p : path) {
    if (!to_wire(p, r.mission.segments[r.mission.count])) {
      r.error = "segment " + std::to_string(r.mission.count) +
                " has a value beyond the wire's fields (positions +-21,474 km at 1 cm)";
      return r;
    }
    ++r.mission.count;
  }
  return r;
}

UploadResult upload_mission(hal::CanBus& bus, hal::Clock& clock, const BusCredentials& credentials,
                            const m::WireMission& mission, int attempts, hal::Micros timeout_us) {
  UploadResult result;
  const std::vector<std::uint8_t> bytes = upload_bytes(mission);
  if (bytes.empty()) {
    result.error = "the mission has no segments to upload";
    return result;
  }
  if (bus.set_filters(kAnswerFilter) != hal::IoStatus::kOk) {
    result.error = "the bus refused the mission answer's filter";
    return result;
  }
  for (result.attempts = 1; result.attempts <= attempts; ++result.attempts) {
    const std::vector<std::uint8_t> answer = exchange(bus, clock, credentials, bytes, timeout_us);
    if (!answer.empty() && m::decode_ack(answer, result.ack)) {
      return result;
    }
  }
  result.attempts = attempts;
  result.error = "no authenticated answer from the node to the mission upload (" +
                 std::to_string(attempts) +
                 " attempts; a node with another bus key, or a freshness file behind the "
                 "node's, gets none)";
  return result;
}

ReadBackResult read_back_mission(hal::CanBus& bus, hal::Clock& clock,
                                 const BusCredentials& credentials, int attempts,
                                 hal::Micros timeout_us) {
  ReadBackResult result;
  if (bus.set_filters(kAnswerFilter) != hal::IoStatus::kOk) {
    result.error = "the bus refused the mission answer's filter";
    return result;
  }
  const std::array<std::uint8_t, 1> request{m::kServiceReadBack};
  for (int attempt = 1; attempt <= attempts; ++attempt) {
    const std::vector<std::uint8_t> answer = exchange(bus, clock, credentials, request, timeout_us);
    if (answer.empty()) {
      continue;
    }
    if (answer[0] == m::kServiceData) {
      result.stored = true;
      result.upload.assign(answer.begin() + 1, answer.end());
      return result;
    }
    m::Ack ack;
    if (m::decode_ack(answer, ack)) {
      return result;  // no mission stored
    }
  }
  result.error = "no authenticated answer from the node to the mission read-back (" +
                 std::to_string(attempts) + " attempts)";
  return result;
}

KeyChangeResult change_key(hal::CanBus& bus, hal::Clock& clock, const BusCredentials& credentials,
                           std::span<const std::uint8_t, 16> next, int attempts,
                           hal::Micros timeout_us) {
  KeyChangeResult result;
  if (bus.set_filters(kAnswerFilter) != hal::IoStatus::kOk) {
    result.error = "the bus refused the mission answer's filter";
    return result;
  }
  const std::vector<std::uint8_t> request =
      key_change_request(credentials.key, credentials.key_id, next);
  if (request.empty()) {
    result.error = "the new key could not be wrapped";
    return result;
  }
  for (int attempt = 1; attempt <= attempts; ++attempt) {
    const std::vector<std::uint8_t> answer = exchange(bus, clock, credentials, request, timeout_us);
    if (const auto decoded = m::decode_key_answer(answer)) {
      result.answer = *decoded;
      return result;
    }
  }
  result.error = "no authenticated answer from the node to the key change (" +
                 std::to_string(attempts) +
                 " attempts; it may hold another key, or have changed it with the answer lost: "
                 "try the new key)";
  return result;
}

}  // namespace auv::sim
