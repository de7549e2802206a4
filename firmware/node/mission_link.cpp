// The node's end of the mission transfer.
#include "firmware/node/mission_link.hpp"

#include <array>
#include <optional>

#include "firmware/protocol/key_change_wire.hpp"

namespace auv::node::inline AUV_CORE_VARIANT {

namespace m = protocol::mission;
namespace isotp = protocol::isotp;

namespace {

std::uint64_t micros(hal::Micros now_us) {
  return now_us > 0 ? static_cast<std::uint64_t>(now_us) : 0u;
}

}  // namespace

MissionLink::MissionLink(hal::CanBus& bus, protocol::KeyRing& keys, hal::FreshnessStore& store)
    : bus_(bus), keys_(keys), freshness_(store) {
  isotp::ReceiverConfig rc;
  rc.rx_id = kMissionRxId;
  rc.tx_id = kMissionTxId;
  // All consecutive frames after one flow control, 1 ms apart: a node polling its socket
  // every millisecond keeps up, and a 64-segment mission takes 0.27 s.
  rc.block_size = 0;
  rc.st_min_raw = 0x01;
  isotp::SenderConfig sc;
  sc.tx_id = kMissionTxId;
  sc.rx_id = kMissionRxId;
  // Both configurations are constants that configure() accepts (tests/node).
  (void)rx_.configure(rc);
  (void)tx_.configure(sc);
}

void MissionLink::send(const protocol::CanFrame& frame) {
  if (!queue_.empty() || bus_.send(frame) == hal::IoStatus::kLater) {
    if (!queue_.push(frame)) {
      ++counters_.frames_dropped;
    }
  }
}

protocol::NodeHealth health_report(const MissionLinkCounters& link,
                                   std::uint32_t contract_violations) {
  const auto low8 = [](std::uint32_t x) { return static_cast<std::uint8_t>(x & 0xFFu); };
  protocol::NodeHealth h;
  h.missions_stored = low8(link.missions_stored);
  h.missions_refused = low8(link.missions_refused);
  h.transfers_dropped = low8(link.transfers_dropped);
  h.frames_ignored = low8(link.frames_ignored);
  h.contract_violations = static_cast<std::uint16_t>(contract_violations & 0xFFFFu);
  return h;
}

protocol::NodeAuth auth_report(const MissionLinkCounters& link) {
  const auto low16 = [](std::uint32_t x) { return static_cast<std::uint16_t>(x & 0xFFFFu); };
  protocol::NodeAuth a;
  a.requests_forged = low16(link.requests_forged);
  a.requests_stale = low16(link.requests_stale);
  a.requests_unknown_key = low16(link.requests_unknown_key);
  return a;
}

bool MissionLink::on_frame(const protocol::CanFrame& frame, hal::Micros now_us, MissionGate gate) {
  if (frame.id == kMissionTxId) {
    return true;  // our own id: another sender on it is a stranger's, and not ours to use
  }
  if (frame.id != kMissionRxId) {
    return false;
  }
  const std::uint64_t now = micros(now_us);
  // The same id carries the operator's data frames and its flow control for our answers.
  if (isotp::frame_type(frame) == isotp::FrameType::kFlowControl) {
    tx_.on_frame(frame, now);
    service(now_us);
    return true;
  }
  const isotp::RxResult r = rx_.on_frame(frame, now);
  if (r.send_flow_control) {
    send(r.flow_control);
  }
  if (r.interrupted) {
    ++counters_.transfers_dropped;
  }
  switch (r.outcome) {
    case isotp::RxOutcome::kComplete:
      ++counters_.messages;
      on_message(rx_.message(), now_us, gate);
      break;
    case isotp::RxOutcome::kIgnored:
      ++counters_.frames_ignored;
      break;
    case isotp::RxOutcome::kSequenceError:
    case isotp::RxOutcome::kOverflow:
    case isotp::RxOutcome::kTimeout:
      ++counters_.transfers_dropped;
      break;
    case isotp::RxOutcome::kNotForUs:
    case isotp::RxOutcome::kInProgress:
      break;
  }
  service(now_us);
  return true;
}

void MissionLink::service(hal::Micros now_us) {
  const std::uint64_t now = micros(now_us);
  if (rx_.poll(now) == isotp::RxOutcome::kTimeout) {
    ++counters_.transfers_dropped;
  }
  protocol::CanFrame frame;
  while (!queue_.empty()) {
    if (bus_.send(queue_.front()) == hal::IoStatus::kLater) {
      return;
    }
    (void)queue_.pop(frame);
  }
  for (int sent = 0; sent < 64; ++sent) {  // bounded: one call never runs a whole transfer
    const isotp::TxStep step = tx_.next(now, frame);
    if (step == isotp::TxStep::kFrame) {
      send(frame);
      if (!queue_.empty()) {
        return;
      }
      continue;
    }
    if (step == isotp::TxStep::kFailed) {
      ++counters_.answers_failed;
    }
    return;
  }
}

void MissionLink::count_result(const m::DecodeResult& result) {
  counters_.last_result = result.result;
  counters_.last_index = result.index;
  if (result.result == m::MissionResult::kOk) {
    ++counters_.missions_stored;
  } else {
    ++counters_.missions_refused;
  }
}

m::DecodeResult MissionLink::store_checked(const m::MissionView& view) {
  const m::DecodeResult check = check_mission(view, limits_);
  if (check.result == m::MissionResult::kOk) {
    const auto bytes = view.bytes();
    for (std::size_t i = 0; i < bytes.size(); ++i) {
      stored_bytes_[i] = bytes[i];
    }
    stored_size_ = bytes.size();
    // The view of the node's own copy; parsing it again cannot fail (the same bytes).
    (void)m::MissionView::parse(std::span<const std::uint8_t>(stored_bytes_.data(), stored_size_),
                                stored_);
    changed_ = true;
  }
  count_result(check);
  return check;
}

void MissionLink::on_message(std::span<const std::uint8_t> sealed, hal::Micros now_us,
                             MissionGate gate) {
  const m::OpenedRequest request = m::open_request(keys_.key(), keys_.id(), sealed);
  if (request.status == m::RequestStatus::kUnknownKey) {
    ++counters_.requests_unknown_key;  // an operator with another key, or a stranger
    return;
  }
  if (request.status != m::RequestStatus::kOk) {
    ++counters_.requests_forged;  // a stranger's, or the wrong key: no answer
    return;
  }
  if (!freshness_.take(request.value)) {
    ++counters_.requests_stale;  // a recording played back (or a store that failed)
    return;
  }
  request_value_ = request.value;
  const std::span<const std::uint8_t> bytes = request.message;
  if (bytes[0] == m::kServiceKeyChange) {
    change_key(bytes, now_us, gate);
    return;
  }
  if (bytes.size() == 1 && bytes[0] == m::kServiceReadBack) {
    if (!has_mission()) {
      answer_ack(m::MissionResult::kNoMission, m::kNoIndex, 0, now_us);
      return;
    }
    const std::array<std::uint8_t, 1> head{m::kServiceData};
    answer(head, stored_.bytes(), now_us);
    return;
  }
  m::MissionView view;
  m::DecodeResult result = m::MissionView::parse(bytes, view);
  const std::uint16_t id = result.result == m::MissionResult::kOk ? view.id() : 0;
  if (result.result != m::MissionResult::kOk) {
    count_result(result);
  } else if (gate == MissionGate::kClosed) {
    result = {m::MissionResult::kBusy, m::kNoIndex};
    count_result(result);
  } else {
    // The view lies in the receiver's buffer, which no frame touches before this returns.
    result = store_checked(view);
  }
  answer_ack(result.result, result.index, id, now_us);
}

void MissionLink::change_key(std::span<const std::uint8_t> bytes, hal::Micros now_us,
                             MissionGate gate) {
  std::array<std::uint8_t, hal::kBusKeyBytes> next{};
  m::KeyChangeResult result = m::KeyChangeResult::kOk;
  const std::optional<m::KeyChangeRequest> request = m::decode_key_change(bytes);
  if (!request) {
    result = m::KeyChangeResult::kBadLength;
  } else if (gate != MissionGate::kIdle) {
    result = m::KeyChangeResult::kBusy;  // the streams in flight would be refused
  } else if (request->new_id != keys_.next_id()) {
    result = m::KeyChangeResult::kBadId;
  } else if (crypto::aes_key_unwrap(keys_.key().cipher(), request->wrapped, next) !=
             crypto::KeyWrapStatus::kOk) {
    result = m::KeyChangeResult::kBadWrap;
  } else {
    std::uint8_t any = 0;
    for (const std::uint8_t b : next) {
      any = static_cast<std::uint8_t>(any | b);
    }
    if (any == 0) {
      result = m::KeyChangeResult::kWeakKey;  // what an erased key page reads as zero
    } else if (!keys_.store(next, request->new_id)) {
      result = m::KeyChangeResult::kStoreFailed;
    }
  }
  const bool changed = result == m::KeyChangeResult::kOk;
  const m::KeyAnswer answer_bytes{result, changed ? request->new_id : keys_.id()};
  // Sealed under the key the request came under, before the switch.
  answer(m::encode_key_answer(answer_bytes), {}, now_us);
  if (changed) {
    keys_.use(next, request->new_id);
    ++counters_.keys_changed;
  } else {
    ++counters_.keys_refused;
  }
  volatile std::uint8_t* wipe = next.data();  // the new key lives on in the ring only
  for (std::size_t i = 0; i < next.size(); ++i) {
    wipe[i] = 0;
  }
}

void MissionLink::answer_ack(m::MissionResult result, std::uint8_t index, std::uint16_t id,
                             hal::Micros now_us) {
  m::Ack ack;
  ack.result = result;
  ack.index = index;
  ack.id = id;
  if (has_mission()) {
    ack.count = stored_.count();
    ack.crc = stored_.crc();  // computed over the stored bytes, not copied from them
  }
  const auto bytes = m::encode_ack(ack);
  answer(bytes, {}, now_us);
}

void MissionLink::answer(std::span<const std::uint8_t> head, std::span<const std::uint8_t> body,
                         hal::Micros now_us) {
  if (tx_.busy()) {
    ++counters_.answers_failed;  // the last answer is still going out; the new one is lost
    return;
  }
  const auto compose = [&](std::span<std::uint8_t> buffer) -> std::size_t {
    const std::size_t length = head.size() + body.size();
    if (length > buffer.size()) {
      return 0;
    }
    for (std::size_t i = 0; i < head.size(); ++i) {
      buffer[i] = head[i];
    }
    for (std::size_t i = 0; i < body.size(); ++i) {
      buffer[head.size() + i] = body[i];
    }
    return m::seal_answer(keys_.key(), request_value_, buffer, length);
  };
  if (tx_.start_composed(compose, micros(now_us)) != isotp::TxError::kNone) {
    ++counters_.answers_failed;
  }
}

}  // namespace auv::node::inline AUV_CORE_VARIANT
