// Freshness, open groups and tags of a sender (tx_sequencer.hpp).
#include "firmware/protocol/tx_sequencer.hpp"

#include "firmware/contract/contract.hpp"

#include "firmware/protocol/signal_codec.hpp"

namespace auv::protocol {

TxSequencer::TxSequencer(const crypto::CmacKey& key, hal::FreshnessStore& store, Node self)
    : key_(key), store_(store) {
  for (std::size_t k = 0; k < seal::kStreamCount; ++k) {
    StreamState& s = streams_[k];
    s.sends = kLayouts[message_index(seal::kStreamSeals[k])].sender == self;
    if (!s.sends) {
      continue;
    }
    std::uint64_t stored = 0;
    const hal::FreshnessStatus status = store_.load(k, stored);
    if (status == hal::FreshnessStatus::kOk && stored <= freshness::kLastValue) {
      s.fresh.resume(static_cast<std::uint32_t>(stored));
    } else if (status == hal::FreshnessStatus::kMissing) {
      s.fresh.resume(std::nullopt);
    }
    // Otherwise not resumed: a store that fails its checks stops the stream.
  }
}

std::uint8_t TxSequencer::next_counter_of_seal(std::size_t seal_index) const {
  const std::size_t k = seal::stream_of(seal_index);
  return k < seal::kStreamCount
             ? static_cast<std::uint8_t>(streams_[k].fresh.next() & e2e::kCounterMask)
             : std::uint8_t{0};
}

void TxSequencer::join_group(std::size_t index, const CanFrame& frame) {
  const seal::Place place = seal::kPlaces[index];
  frame_[index] = frame;
  members_[place.seal_index] =
      static_cast<std::uint16_t>(members_[place.seal_index] | (1u << place.position));
}

bool TxSequencer::pending(std::uint16_t seal_id) const {
  const std::size_t index = message_index(seal_id);
  return index < kMessageCount && members_[index] != 0;
}

bool TxSequencer::freshness_due(std::uint16_t seal_id) const {
  const std::size_t index = message_index(seal_id);
  const std::size_t stream = index < kMessageCount ? seal::stream_of(index) : seal::kStreamCount;
  if (stream >= seal::kStreamCount || !streams_[stream].sends) {
    return false;
  }
  bool asks = false;
  for (const StreamState& s : streams_) {
    asks = asks || (!s.sends && s.request.has_value());
  }
  return streams_[stream].fresh.sync_due() || asks;
}

void TxSequencer::raise(Stream stream, std::uint32_t floor) {
  StreamState& s = streams_[static_cast<std::size_t>(stream)];
  if (!s.sends) {
    return;
  }
  if (members_[message_index(seal::kStreamSeals[static_cast<std::size_t>(stream)])] == 0) {
    s.fresh.raise_above(floor);  // no frame carries the old counter yet
  } else if (!s.raise || floor > *s.raise) {
    s.raise = floor;
  }
}

void TxSequencer::ask(Stream stream, std::uint32_t floor) {
  streams_[static_cast<std::size_t>(stream)].request = floor;
}

bool TxSequencer::persist(std::size_t stream) {
  freshness::SenderFreshness& fresh = streams_[stream].fresh;
  if (const std::optional<std::uint32_t> reserve = fresh.due_write()) {
    if (store_.store(stream, *reserve) == hal::FreshnessStatus::kOk) {
      fresh.written(*reserve);
    }
  }
  return fresh.ready();
}

std::optional<CanFrame> TxSequencer::freshness_frame(std::size_t seal_index, std::size_t stream) {
  const std::size_t member = seal::freshness_member(seal_index);
  StreamState& own = streams_[stream];
  std::array<std::uint64_t, 3> fields{};
  if (own.fresh.sync_due()) {
    fields = {static_cast<std::uint64_t>(FreshnessKind::Sync), stream, own.fresh.next()};
    own.fresh.sync_sent();
  } else {
    // A request for a peer's stream, if this side asks one.
    std::size_t asked = seal::kStreamCount;
    for (std::size_t k = 0; k < seal::kStreamCount && asked == seal::kStreamCount; ++k) {
      asked = !streams_[k].sends && streams_[k].request ? k : asked;
    }
    if (asked == seal::kStreamCount) {
      return std::nullopt;
    }
    fields = {static_cast<std::uint64_t>(FreshnessKind::Request), asked, *streams_[asked].request};
    streams_[asked].request.reset();
  }
  const CanFrame frame = pack(kLayouts[member], fields, next_counter_of_seal(seal_index)).frame;
  join_group(member, frame);
  return frame;
}

SealFrames TxSequencer::seal(std::uint16_t seal_id) {
  const std::size_t index = message_index(seal_id);
  const std::size_t stream = seal::stream_of(index);
  const MessageLayout& spec = kLayouts[index];
  SealFrames out;
  if (stream >= seal::kStreamCount || !streams_[stream].sends || !persist(stream)) {
    members_[index] = 0;
    ++groups_dropped_;
    return out;
  }
  if (const std::optional<CanFrame> extra = freshness_frame(index, stream)) {
    out.frames[out.count++] = *extra;
  }
  StreamState& s = streams_[stream];
  const std::uint32_t value = s.fresh.take();
  const auto counter = static_cast<std::uint8_t>(value & e2e::kCounterMask);
  const std::uint16_t members = members_[index];
  AUV_EXPECTS(members != 0);  // callers seal only a group with a member (members >= 1)
  std::array<std::uint64_t, 3> fields{(value >> 4) & 0xFu, members, 0};
  // The tag covers the seal's counter, freshness bits and members, not itself: pack once
  // without it, then with it. Table order is member order.
  seal::Digest digest(key_, value, pack(spec, fields, counter).frame);
  for (std::size_t i = 0; i < kMessageCount; ++i) {
    const seal::Place place = seal::kPlaces[i];
    if (i != index && place.seal_index == index && ((members >> place.position) & 1u) != 0) {
      digest.add(frame_[i]);
    }
  }
  members_[index] = 0;
  fields[2] = digest.tag();
  out.frames[out.count++] = pack(spec, fields, counter).frame;
  if (s.raise) {  // after the group: its members carry the counter of the value just taken
    s.fresh.raise_above(*s.raise);
    s.raise.reset();
  }
  return out;
}

}  // namespace auv::protocol
