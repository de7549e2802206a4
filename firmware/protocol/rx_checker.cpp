// Receive side: stateless checks, holding member frames, matching and committing seals.
#include "firmware/protocol/rx_checker.hpp"

#include "firmware/protocol/bits.hpp"
#include "firmware/protocol/e2e.hpp"
#include "firmware/protocol/signal_codec.hpp"

namespace auv::protocol {
namespace {

bool same_frame(const CanFrame& a, const CanFrame& b) {
  if (a.id != b.id || a.dlc != b.dlc) {
    return false;
  }
  for (std::size_t i = 0; i < a.dlc && i < kMaxDlc; ++i) {
    if (a.data[i] != b.data[i]) {
      return false;
    }
  }
  return true;
}

}  // namespace

RxChecker::RxChecker(const crypto::CmacKey& key, hal::FreshnessStore& store, Node self)
    : key_(key), store_(store) {
  for (std::size_t k = 0; k < seal::kStreamCount; ++k) {
    StreamState& s = streams_[k];
    s.receives = kMessages[message_index(seal::kStreamSeals[k])].receiver == self;
    std::uint64_t stored = 0;
    const hal::FreshnessStatus status =
        s.receives ? store_.load(k, stored) : hal::FreshnessStatus::kBadSender;
    if (status == hal::FreshnessStatus::kOk && stored <= freshness::kLastValue) {
      s.fresh.resume(static_cast<std::uint32_t>(stored));
      s.usable = true;
    } else if (status == hal::FreshnessStatus::kMissing) {
      s.fresh.resume(std::nullopt);
      s.usable = true;
    }
  }
}

const RxChecker::StreamState& RxChecker::stream_of_message(std::size_t message) const {
  const std::size_t k = seal::stream_of(seal::kPlaces[message].seal_index);
  return streams_[k < seal::kStreamCount ? k : 0];
}

std::optional<std::uint32_t> RxChecker::request(Stream stream) const {
  const StreamState& s = streams_[static_cast<std::size_t>(stream)];
  return s.receives && s.usable ? s.fresh.request() : std::nullopt;
}

RxStatus RxChecker::check(const CanFrame& frame) {
  committed_count_ = 0;
  const Integrity integrity = check_integrity(frame);
  RxStatus status = integrity.status;
  if (status == RxStatus::kOk) {
    status = check_ranges(*integrity.message, frame);
  }
  if (status == RxStatus::kOk) {
    const auto index = static_cast<std::size_t>(integrity.message - kMessages.data());
    status = seal::is_seal(*integrity.message) ? check_seal(index, frame) : hold(index, frame);
  }
  count(status);
  return status;
}

RxStatus RxChecker::hold(std::size_t message, const CanFrame& frame) {
  const std::uint32_t last = stream_of_message(message).fresh.last();
  if (last != 0 && e2e::counter_of(frame) == (last & e2e::kCounterMask)) {
    return RxStatus::kRepeatedCounter;
  }
  for (std::uint32_t m = used_; m != 0; m &= m - 1u) {
    if (same_frame(held_[lowest_slot(m)].frame, frame)) {
      return RxStatus::kRepeatedCounter;
    }
  }
  const std::size_t s = free_slot();
  if (is_used(s)) {
    ++counters_.unsealed;  // no seal came for it in time
  }
  Held& slot = held_[s];
  slot.frame = frame;
  slot.arrival = arrivals_++;
  slot.message = static_cast<std::uint8_t>(message);
  used_ |= slot_bit(s);
  return RxStatus::kPending;
}

bool RxChecker::in_window(const Held& h) const {
  const std::uint32_t last = stream_of_message(h.message).fresh.last();
  const std::uint8_t gap = e2e::counter_delta(static_cast<std::uint8_t>(last & e2e::kCounterMask),
                                              e2e::counter_of(h.frame));
  return last == 0 || (gap >= 1 && gap <= kMaxSealGap);
}

std::size_t RxChecker::free_slot() const {
  if (used_ != kAllSlots) {
    return lowest_slot(~used_ & kAllSlots);  // the lowest free slot
  }
  std::size_t oldest = 0;
  std::size_t oldest_unusable = kStageCapacity;
  for (std::size_t s = 0; s < kStageCapacity; ++s) {
    const Held& h = held_[s];
    const auto age = [this](const Held& x) { return arrivals_ - x.arrival; };
    if (age(h) > age(held_[oldest])) {
      oldest = s;
    }
    if (!in_window(h) &&
        (oldest_unusable == kStageCapacity || age(h) > age(held_[oldest_unusable]))) {
      oldest_unusable = s;
    }
  }
  return oldest_unusable < kStageCapacity ? oldest_unusable : oldest;
}

RxStatus RxChecker::check_seal(std::size_t seal, const CanFrame& frame) {
  const std::uint8_t counter = e2e::counter_of(frame);
  const std::size_t k = seal::stream_of(seal);
  if (k >= seal::kStreamCount || !streams_[k].receives || !streams_[k].usable) {
    return RxStatus::kSkippedCounter;  // not a stream this side may accept
  }
  StreamState& stream = streams_[k];
  const std::uint64_t word = bits::load(frame);
  const auto sent = static_cast<std::uint32_t>(counter | bits::extract(word, 12, 4) << 4);
  const auto members = static_cast<std::uint16_t>(bits::extract(word, 16, 16));
  const auto tag = static_cast<std::uint32_t>(bits::extract(word, 32, 32));
  const std::uint32_t last = stream.fresh.last();
  if (last != 0 && sent == (last & freshness::kSentMask)) {
    return RxStatus::kRepeatedCounter;
  }
  std::array<std::uint32_t, kMaxValues> values{};
  const std::size_t value_count = candidate_values(seal, sent, counter, members, values);
  if (value_count == 0) {
    if (stale_but_genuine(seal, frame, members, tag, counter, sent)) {
      stream.fresh.note_behind();  // its sender is behind: ask it to move on (request())
    }
    return RxStatus::kSkippedCounter;
  }
  for (std::size_t v = 0; v < value_count; ++v) {
    if (find_group(seal, frame, members, tag, counter, values[v]) != Match::kUnique ||
        !sync_agrees(seal, members, values[v])) {
      continue;
    }
    if (const std::optional<std::uint32_t> floor = stream.fresh.due_write(values[v])) {
      if (store_.store(k, *floor) != hal::FreshnessStatus::kOk) {
        ++counters_.store_failed;
        return RxStatus::kBadSeal;  // counted apart: the store, not the seal, failed
      }
      stream.fresh.written(*floor);
    }
    stream.fresh.accept(values[v]);
    commit(seal, members);
    return RxStatus::kOk;
  }
  return RxStatus::kBadSeal;
}

template <class Usable>
std::size_t RxChecker::add_held_syncs(std::size_t seal, std::uint8_t counter, std::size_t n,
                                      std::array<std::uint32_t, kMaxValues>& values,
                                      Usable usable) const {
  const std::size_t member = seal::freshness_member(seal);
  for (std::uint32_t m = used_; m != 0 && n < values.size(); m &= m - 1u) {
    const Held& h = held_[lowest_slot(m)];
    if (h.message != member || e2e::counter_of(h.frame) != counter) {
      continue;
    }
    const std::uint64_t word = bits::load(h.frame);
    const auto value = static_cast<std::uint32_t>(bits::extract(word, 16, 32));
    bool known = false;
    for (std::size_t i = 0; i < n; ++i) {
      known = known || values[i] == value;
    }
    if (static_cast<FreshnessKind>(bits::extract(word, 12, 2)) == FreshnessKind::Sync && !known &&
        usable(value)) {
      values[n++] = value;
    }
  }
  return n;
}

std::size_t RxChecker::candidate_values(std::size_t seal, std::uint32_t sent, std::uint8_t counter,
                                        std::uint16_t members,
                                        std::array<std::uint32_t, kMaxValues>& values) const {
  // One value at most: every value tried multiplies a forger's chances (with the choices of
  // held frames). A group that names its *_FRESHNESS member says where the stream is: the
  // smallest sync held for it (a value the receiver could not rebuild: no history, or a
  // stream beyond the window), which the tag then confirms; else the rebuilt value.
  const freshness::ReceiverFreshness& fresh = streams_[seal::stream_of(seal)].fresh;
  const std::uint8_t position = seal::kPlaces[seal::freshness_member(seal)].position;
  if (((members >> position) & 1u) != 0) {
    const std::size_t n = add_held_syncs(seal, counter, 0, values, [&](std::uint32_t value) {
      return fresh.sync_usable(value, sent);
    });
    for (std::size_t i = 1; i < n; ++i) {
      values[0] = values[i] < values[0] ? values[i] : values[0];
    }
    if (n > 0) {
      return 1;
    }
  }
  if (const std::optional<std::uint32_t> rebuilt = fresh.value_of(sent)) {
    values[0] = *rebuilt;
    return 1;
  }
  return 0;
}

bool RxChecker::stale_but_genuine(std::size_t seal, const CanFrame& frame, std::uint16_t members,
                                  std::uint32_t tag, std::uint8_t counter, std::uint32_t sent) {
  // Evidence, not a guess: the tag holds with a value at or below the last accepted one (the
  // largest with the seal's bits, or a SYNC's), so the sender has the key and is behind (a
  // lost store; or a recording played back, which a request only moves further on). A
  // stranger's seal without the key gives none, so it makes no request and no traffic.
  const freshness::ReceiverFreshness& fresh = streams_[seal::stream_of(seal)].fresh;
  const std::uint32_t last = fresh.last();
  std::array<std::uint32_t, kMaxValues> values{};
  std::size_t n = 0;
  const std::uint32_t below = last - ((last - sent) & freshness::kSentMask);
  if (below != 0 && below <= last && last - below <= freshness::kWindow) {
    values[n++] = below;
  }
  n = add_held_syncs(seal, counter, n, values, [&](std::uint32_t value) {
    return value != 0 && value <= last && (value & freshness::kSentMask) == sent;
  });
  for (std::size_t v = 0; v < n; ++v) {
    if (find_group(seal, frame, members, tag, counter, values[v]) == Match::kUnique &&
        sync_agrees(seal, members, values[v])) {
      return true;
    }
  }
  return false;
}

bool RxChecker::sync_agrees(std::size_t seal, std::uint16_t members, std::uint32_t value) const {
  const std::size_t member = seal::freshness_member(seal);
  const std::uint8_t position = seal::kPlaces[member].position;
  if (((members >> position) & 1u) == 0) {
    return true;
  }
  const std::uint64_t word = bits::load(held_[chosen_[position]].frame);
  return static_cast<FreshnessKind>(bits::extract(word, 12, 2)) != FreshnessKind::Sync ||
         static_cast<std::uint32_t>(bits::extract(word, 16, 32)) == value;
}

RxChecker::Match RxChecker::find_group(std::size_t seal, const CanFrame& seal_frame,
                                       std::uint16_t members, std::uint32_t tag,
                                       std::uint8_t counter, std::uint32_t value) {
  // The held frames of each member the seal names, with its counter, as runs in one list
  // (counted per member position, then placed: two passes over the held frames).
  std::array<std::uint8_t, seal::kMaxMembers> per_position{};
  for (std::uint32_t m = used_; m != 0; m &= m - 1u) {
    const Held& h = held_[lowest_slot(m)];
    const seal::Place place = seal::kPlaces[h.message];
    if (place.seal_index == seal && ((members >> place.position) & 1u) != 0 &&
        e2e::counter_of(h.frame) == counter) {
      ++per_position[place.position];
    }
  }
  std::array<std::uint8_t, seal::kMaxMembers> position{};
  std::array<std::uint8_t, seal::kMaxMembers> first{};
  std::array<std::uint8_t, seal::kMaxMembers> count{};
  std::array<std::uint8_t, seal::kMaxMembers> run_of{};  // position -> k
  std::size_t named = 0;
  std::size_t listed = 0;
  std::uint32_t choices = 1;
  for (std::size_t p = 0; p < seal::kMaxMembers; ++p) {
    if (((members >> p) & 1u) == 0) {
      continue;
    }
    if (per_position[p] == 0) {
      return Match::kNone;  // a member of the group never arrived (or fell out)
    }
    choices *= per_position[p];
    if (choices > kMaxChoices) {
      return Match::kAmbiguous;
    }
    position[named] = static_cast<std::uint8_t>(p);
    first[named] = static_cast<std::uint8_t>(listed);
    count[named] = per_position[p];
    run_of[p] = static_cast<std::uint8_t>(named);
    listed += per_position[p];
    ++named;
  }
  std::array<std::uint8_t, kStageCapacity> slots{};
  std::array<std::uint8_t, seal::kMaxMembers> placed{};
  for (std::uint32_t m = used_; m != 0; m &= m - 1u) {
    const std::size_t s = lowest_slot(m);
    const Held& h = held_[s];
    const seal::Place place = seal::kPlaces[h.message];
    if (place.seal_index == seal && ((members >> place.position) & 1u) != 0 &&
        e2e::counter_of(h.frame) == counter) {
      const std::size_t k = run_of[place.position];
      slots[first[k] + placed[k]++] = static_cast<std::uint8_t>(s);
    }
  }
  // Every choice in turn (mixed radix, the last member fastest); the tag's state before
  // each member is kept, so a change recomputes only from the member that changed.
  std::array<std::uint8_t, seal::kMaxMembers> digit{};
  std::array<seal::Digest, seal::kMaxMembers + 1> state{};
  state[0] = seal::Digest(key_, value, seal_frame);
  std::size_t valid = 0;  // state[0..valid] belong to the current choice
  std::uint32_t matches = 0;
  for (std::uint32_t choice = 0; choice < choices; ++choice) {
    for (std::size_t k = valid; k < named; ++k) {
      state[k + 1] = state[k];
      state[k + 1].add(held_[slots[first[k] + digit[k]]].frame);
    }
    if (state[named].tag() == tag) {
      if (++matches > 1) {
        return Match::kAmbiguous;
      }
      for (std::size_t k = 0; k < named; ++k) {
        chosen_[position[k]] = slots[first[k] + digit[k]];
      }
    }
    std::size_t k = named;
    while (k > 0) {
      --k;
      if (digit[k] + 1u < count[k]) {
        ++digit[k];
        break;
      }
      digit[k] = 0;
    }
    valid = k;
  }
  return matches == 1 ? Match::kUnique : Match::kNone;
}

void RxChecker::commit(std::size_t seal, std::uint16_t members) {
  for (std::size_t p = 0; p < seal::kMaxMembers; ++p) {
    if (((members >> p) & 1u) == 0) {
      continue;
    }
    committed_[committed_count_++] = CommittedFrame(held_[chosen_[p]].frame);
    used_ &= ~slot_bit(chosen_[p]);
    ++counters_.accepted;
  }
  // What else was held for this group is a stranger's, or left from a lost group.
  for (std::uint32_t m = used_; m != 0; m &= m - 1u) {
    const std::size_t s = lowest_slot(m);
    if (seal::kPlaces[held_[s].message].seal_index == seal) {
      used_ &= ~slot_bit(s);
      ++counters_.unsealed;
    }
  }
  ++counters_.accepted;
}

std::size_t RxChecker::held() const {
  return static_cast<std::size_t>(std::popcount(used_));
}

void RxChecker::resynchronise() {
  counters_.unsealed += static_cast<std::uint32_t>(std::popcount(used_));
  used_ = 0;
  committed_count_ = 0;
}

void RxChecker::count(RxStatus status) {
  switch (status) {
    case RxStatus::kOk:       // counted per released frame in commit()
    case RxStatus::kPending:  // counted when released or dropped
      break;
    case RxStatus::kUnknownId:
      ++counters_.unknown_id;
      break;
    case RxStatus::kWrongDlc:
      ++counters_.wrong_dlc;
      break;
    case RxStatus::kBadCrc:
      ++counters_.bad_crc;
      break;
    case RxStatus::kRepeatedCounter:
      ++counters_.repeated_counter;
      break;
    case RxStatus::kSkippedCounter:
      ++counters_.skipped_counter;
      break;
    case RxStatus::kOutOfRange:
      ++counters_.out_of_range;
      break;
    case RxStatus::kBadSeal:
      ++counters_.bad_seal;
      break;
  }
}

}  // namespace auv::protocol
