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

/// Puts `total` into rank[from..], each at most its count - 1, as far back as they allow:
/// the lexicographically first ranks of that sum. Contract: they hold it.
void fill_back(std::span<std::uint8_t> rank, std::span<const std::uint8_t> counts, std::size_t from,
               std::uint32_t total) {
  for (std::size_t j = rank.size(); j-- > from;) {
    const std::uint32_t most = counts[j] - 1u;
    const std::uint32_t r = total < most ? total : most;
    rank[j] = static_cast<std::uint8_t>(r);
    total -= r;
  }
}

/// The next choice's ranks (of runs with `counts` frames): the same sum's next in
/// lexicographic order, else the first of the next sum; false when every choice was tried
/// (the largest sum is `most`).
bool next_choice(std::span<std::uint8_t> rank, std::span<const std::uint8_t> counts,
                 std::uint32_t& sum, std::uint32_t most) {
  if (rank.empty()) {
    return false;  // a seal that names no member has one choice: none
  }
  // The last digit j that can grow while the digits after it give one up; those then as
  // far back as they go.
  std::uint32_t tail = rank[rank.size() - 1];
  for (std::size_t j = rank.size() - 1; j-- > 0;) {
    if (tail > 0 && rank[j] + 1u < counts[j]) {
      ++rank[j];
      fill_back(rank, counts, j + 1, tail - 1);
      return true;
    }
    tail += rank[j];
  }
  if (sum >= most) {
    return false;  // every choice was tried
  }
  ++sum;
  fill_back(rank, counts, 0, sum);
  return true;
}

}  // namespace

RxChecker::RxChecker(const crypto::CmacKey& key, hal::FreshnessStore& store, Node self)
    : key_(key), store_(store) {
  for (std::size_t k = 0; k < seal::kStreamCount; ++k) {
    StreamState& s = streams_[k];
    s.receives = kLayouts[message_index(seal::kStreamSeals[k])].receiver == self;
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
    const std::size_t index = index_of(*integrity.message);
    status = seal::is_seal(*integrity.message) ? check_seal(index, frame) : hold(index, frame);
  }
  count(status);
  return status;
}

RxStatus RxChecker::hold(std::size_t message, const CanFrame& frame) {
  const StreamState& stream = stream_of_message(message);
  if (!stream.receives || !stream.usable) {
    return RxStatus::kSkippedCounter;  // no seal of it is ever taken here: never held
  }
  // A frame with the last accepted group's counter is held too: it may be a restarted
  // sender's (its seal's sync decides); if it is a repeat, it falls out first (in_window).
  for (std::uint32_t m = used_; m != 0; m &= m - 1u) {
    Held& held = held_[lowest_slot(m)];
    if (same_frame(held.frame, frame)) {
      // The same bytes again (a sender whose value did not change since that frame's
      // counter last came round, or a repeat): the held one stands for it, as young as
      // this one, so that the oldest-first rule does not push it out of its group.
      held.arrival = arrivals_++;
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
  const StreamState& stream = stream_of_message(h.message);
  const std::uint32_t last = stream.fresh.last();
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
  std::size_t oldest_old = kStageCapacity;
  for (std::size_t s = 0; s < kStageCapacity; ++s) {
    const Held& h = held_[s];
    const auto age = [this](const Held& x) { return arrivals_ - x.arrival; };
    if (age(h) > age(held_[oldest])) {
      oldest = s;
    }
    // Kept before the others: frames the next seals may carry, for a while. Frames of
    // groups refused while their stream was out of reach stay in that window (their stream's
    // last value does not move), and would push out the frames of the sync group that
    // brings the stream back, each the one before it.
    // And the newest frames, a group's worth, are never the first to go: else the frames
    // of a group that is not kept (a sync group bringing a lost stream back) would push out
    // each other behind frames a stranger sent before them.
    const bool kept = in_window(h) && age(h) <= kKeptArrivals;
    const bool recent = age(h) <= kRecentArrivals;
    if (!recent && (oldest_old == kStageCapacity || age(h) > age(held_[oldest_old]))) {
      oldest_old = s;
    }
    if (!kept && !recent &&
        (oldest_unusable == kStageCapacity || age(h) > age(held_[oldest_unusable]))) {
      oldest_unusable = s;
    }
  }
  if (oldest_unusable < kStageCapacity) {
    return oldest_unusable;
  }
  return oldest_old < kStageCapacity ? oldest_old : oldest;
}

RxStatus RxChecker::check_seal(std::size_t seal, const CanFrame& frame) {
  const std::uint8_t counter = e2e::counter_of(frame);
  const std::size_t k = seal::stream_of(seal);
  if (k >= seal::kStreamCount || !streams_[k].receives || !streams_[k].usable) {
    return RxStatus::kSkippedCounter;  // not a stream this side may accept
  }
  StreamState& stream = streams_[k];
  const std::uint64_t word = bits::load(frame);
  const SealFields fields{static_cast<std::uint32_t>(counter | bits::extract(word, 12, 4) << 4),
                          static_cast<std::uint16_t>(bits::extract(word, 16, 16)),
                          static_cast<std::uint32_t>(bits::extract(word, 32, 32)), counter};
  const std::uint32_t last = stream.fresh.last();
  // The last group's 8 bits: a repeat of it, unless the group's sync says where a restarted
  // sender stands (its first group may carry them, once in 256).
  const bool repeats_last = last != 0 && fields.sent == (last & freshness::kSentMask);
  const freshness::ReceiverFreshness& fresh = stream.fresh;
  const ValueTrial ahead =
      match_seal(seal, frame, fields, repeats_last ? std::nullopt : fresh.value_of(fields.sent),
                 [&](std::uint32_t value) { return fresh.sync_usable(value, fields.sent); });
  if (!ahead.tried) {
    if (repeats_last) {
      return RxStatus::kRepeatedCounter;
    }
    if (stale_but_genuine(seal, frame, fields)) {
      stream.fresh.note_behind();  // its sender is behind: ask it to move on (request())
    }
    return RxStatus::kSkippedCounter;
  }
  if (ahead.match != Match::kFound) {
    return RxStatus::kBadSeal;
  }
  if (const std::optional<std::uint32_t> floor = stream.fresh.due_write(ahead.value)) {
    if (store_.store(k, *floor) != hal::FreshnessStatus::kOk) {
      ++counters_.store_failed;
      return RxStatus::kBadSeal;  // counted apart: the store, not the seal, failed
    }
    stream.fresh.written(*floor);
  }
  stream.fresh.accept(ahead.value);
  commit(seal, fields.members);
  return RxStatus::kOk;
}

template <class SyncUsable>
RxChecker::ValueTrial RxChecker::match_seal(std::size_t seal, const CanFrame& seal_frame,
                                            const SealFields& fields,
                                            std::optional<std::uint32_t> plain,
                                            SyncUsable sync_usable) {
  // The freshness value is a function of the choice of held frames, not a dimension of its
  // own: a group that names its *_FRESHNESS member stands for the value of the chosen
  // frame's sync (or the plain value, for a request); any other group for the plain value
  // (the one rebuilt from the seal's bits). So a seal costs at most kMaxChoices tags,
  // whatever a stranger holds, and its chance of a forgery stays kMaxChoices x 2^-32; and a
  // stranger's sync cannot stand in for the genuine one (each is tried with its own frame).
  ValueTrial trial;
  const std::size_t member = seal::freshness_member(seal);
  const std::uint8_t fresh_position = seal::kPlaces[member].position;
  const bool names_fresh = ((fields.members >> fresh_position) & 1u) != 0;
  // The held frames that may stand for a member the seal names: its counter, and for the
  // *_FRESHNESS member a value to try (values[slot]).
  std::array<std::uint32_t, kStageCapacity> values{};
  std::uint32_t candidates = 0;
  bool fresh_value = false;   // some held *_FRESHNESS frame gives a value to try
  bool fresh_may_be = false;  // some could be this seal's (a request, or a sync of its bits)
  for (std::uint32_t m = used_; m != 0; m &= m - 1u) {
    const std::size_t s = lowest_slot(m);
    const Held& h = held_[s];
    const seal::Place place = seal::kPlaces[h.message];
    if (place.seal_index != seal || ((fields.members >> place.position) & 1u) == 0 ||
        e2e::counter_of(h.frame) != fields.counter) {
      continue;
    }
    if (place.position == fresh_position) {
      const std::uint64_t word = bits::load(h.frame);
      const bool sync =
          static_cast<FreshnessKind>(bits::extract(word, 12, 2)) == FreshnessKind::Sync;
      const auto synced = static_cast<std::uint32_t>(bits::extract(word, 16, 32));
      fresh_may_be =
          fresh_may_be || !sync || (synced != 0 && (synced & freshness::kSentMask) == fields.sent);
      const std::optional<std::uint32_t> value =
          sync ? (sync_usable(synced) ? std::optional<std::uint32_t>(synced) : std::nullopt)
               : plain;
      if (!value) {
        continue;  // stale, or out of reach: no choice with it has a value
      }
      values[s] = *value;
      fresh_value = true;
    }
    candidates |= slot_bit(s);
  }
  // Tried: some choice has a value to try. A seal in reach that names its *_FRESHNESS
  // member while no held frame can be that member (none held, or only syncs whose low bits
  // are not the seal's) lacks a member, as when any other never arrived: tried, a bad seal
  // (no choice verified). A sync with the seal's bits at or below the last accepted value
  // leaves it untried: stale (a skipped counter; stale_but_genuine looks for the evidence
  // that the sender is behind).
  trial.tried =
      names_fresh ? fresh_value || (!fresh_may_be && plain.has_value()) : plain.has_value();
  if (trial.tried) {
    std::uint32_t budget = kMaxChoices;
    trial.match = find_group(seal_frame, fields, candidates, values,
                             names_fresh ? fresh_position : seal::kMaxMembers, plain.value_or(0),
                             budget, trial.value);
  }
  return trial;
}

void RxChecker::newest_first(std::span<std::uint8_t> slots) const {
  const auto age = [this](std::uint8_t s) { return arrivals_ - held_[s].arrival; };
  for (std::size_t i = 1; i < slots.size(); ++i) {  // insertion sort: a handful of slots
    const std::uint8_t s = slots[i];
    std::size_t j = i;
    for (; j > 0 && age(slots[j - 1]) > age(s); --j) {
      slots[j] = slots[j - 1];
    }
    slots[j] = s;
  }
}

bool RxChecker::stale_but_genuine(std::size_t seal, const CanFrame& frame,
                                  const SealFields& fields) {
  // Evidence, not a guess: the tag holds with a value at or below the last accepted one (the
  // largest with the seal's bits, or a SYNC's), so the sender has the key and is behind (a
  // lost store; or a recording played back, which a request only moves further on). A
  // stranger's seal without the key gives none, so it makes no request and no traffic.
  const std::uint32_t last = streams_[seal::stream_of(seal)].fresh.last();
  const std::uint32_t below = last - ((last - fields.sent) & freshness::kSentMask);
  const bool below_usable = below != 0 && below <= last && last - below <= freshness::kWindow;
  const ValueTrial behind = match_seal(
      seal, frame, fields, below_usable ? std::optional<std::uint32_t>(below) : std::nullopt,
      [&](std::uint32_t value) {
        return value != 0 && value <= last && (value & freshness::kSentMask) == fields.sent;
      });
  return behind.match == Match::kFound;
}

RxChecker::Match RxChecker::find_group(const CanFrame& seal_frame, const SealFields& fields,
                                       std::uint32_t candidates,
                                       const std::array<std::uint32_t, kStageCapacity>& values,
                                       std::size_t fresh_position, std::uint32_t plain,
                                       std::uint32_t& budget, std::uint32_t& value) {
  // The candidates of each member the seal names, as runs in one list in member order
  // (counted per member position, then placed: two passes over the candidates).
  std::array<std::uint8_t, seal::kMaxMembers> per_position{};
  for (std::uint32_t m = candidates; m != 0; m &= m - 1u) {
    ++per_position[seal::kPlaces[held_[lowest_slot(m)].message].position];
  }
  std::array<std::uint8_t, seal::kMaxMembers> position{};
  std::array<std::uint8_t, seal::kMaxMembers> first{};
  std::array<std::uint8_t, seal::kMaxMembers> count{};
  std::array<std::uint8_t, seal::kMaxMembers> run_of{};  // position -> k
  std::size_t named = 0;
  std::size_t listed = 0;
  std::size_t fresh_run = seal::kMaxMembers;
  for (std::size_t p = 0; p < seal::kMaxMembers; ++p) {
    if (((fields.members >> p) & 1u) == 0) {
      continue;
    }
    if (per_position[p] == 0) {
      return Match::kNone;  // a member of the group never arrived (or fell out)
    }
    fresh_run = p == fresh_position ? named : fresh_run;
    position[named] = static_cast<std::uint8_t>(p);
    first[named] = static_cast<std::uint8_t>(listed);
    count[named] = per_position[p];
    run_of[p] = static_cast<std::uint8_t>(named);
    listed += per_position[p];
    ++named;
  }
  std::array<std::uint8_t, kStageCapacity> slots{};
  std::array<std::uint8_t, seal::kMaxMembers> placed{};
  for (std::uint32_t m = candidates; m != 0; m &= m - 1u) {
    const std::size_t s = lowest_slot(m);
    const std::size_t k = run_of[seal::kPlaces[held_[s].message].position];
    slots[first[k] + placed[k]++] = static_cast<std::uint8_t>(s);
  }
  // Each member's frames newest first (rank 0 the newest): a genuine group's frames go just
  // before its seal, so what a stranger held earlier (look-alikes, a recording played back)
  // ranks after them, and what it sends after them ranks before them one each.
  for (std::size_t k = 0; k < named; ++k) {
    newest_first(std::span<std::uint8_t>(slots).subspan(first[k], count[k]));
  }
  // The choices by the sum of their ranks, the sum 0 (the newest of every member) first;
  // within a sum in lexicographic order of the ranks, the *_FRESHNESS member's slowest
  // (a change of the value recomputes the whole tag), then the others in member order, the
  // last fastest. The tag's state before each member is kept, so a choice recomputes only
  // from the first member whose frame differs from the last choice's.
  std::array<std::uint8_t, seal::kMaxMembers> order{};  // digit j -> run
  std::size_t n = 0;
  if (fresh_run < named) {
    order[n++] = static_cast<std::uint8_t>(fresh_run);
  }
  for (std::size_t k = 0; k < named; ++k) {
    if (k != fresh_run) {
      order[n++] = static_cast<std::uint8_t>(k);
    }
  }
  std::array<std::uint8_t, seal::kMaxMembers> rank{};   // per digit
  std::array<std::uint8_t, seal::kMaxMembers> ranks{};  // per digit: count of its run
  std::uint32_t most = 0;                               // the largest sum
  for (std::size_t j = 0; j < n; ++j) {
    ranks[j] = count[order[j]];
    most += ranks[j] - 1u;
  }
  std::uint32_t sum = 0;
  std::array<std::uint8_t, seal::kMaxMembers> pick{};   // per run: the slot of this choice
  std::array<std::uint8_t, seal::kMaxMembers> added{};  // per run: the slot state[k+1] holds
  std::array<seal::Digest, seal::kMaxMembers + 1> state{};
  std::size_t valid = 0;  // state[1..valid] hold added[0..valid-1]; state[0] needs started
  bool started = false;
  std::uint32_t state_value = 0;
  for (;;) {
    if (budget == 0) {
      return Match::kExhausted;
    }
    --budget;
    for (std::size_t j = 0; j < n; ++j) {
      pick[order[j]] = slots[first[order[j]] + rank[j]];
    }
    const std::uint32_t v = fresh_run < named ? values[pick[fresh_run]] : plain;
    if (!started || v != state_value) {
      state[0] = seal::Digest(key_, v, seal_frame);
      state_value = v;
      started = true;
      valid = 0;
    }
    std::size_t k = 0;
    while (k < valid && added[k] == pick[k]) {
      ++k;
    }
    for (; k < named; ++k) {
      state[k + 1] = state[k];
      state[k + 1].add(held_[pick[k]].frame);
      added[k] = pick[k];
    }
    valid = named;
    ++counters_.tags_tried;
    if (state[named].tag() == fields.tag) {
      for (std::size_t r = 0; r < named; ++r) {
        chosen_[position[r]] = pick[r];
      }
      value = v;
      return Match::kFound;
    }
    if (!next_choice(std::span<std::uint8_t>(rank).first(n),
                     std::span<const std::uint8_t>(ranks).first(n), sum, most)) {
      return Match::kNone;
    }
  }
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
