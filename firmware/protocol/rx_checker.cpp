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
  const Reference& reference = references_[seal::kPlaces[message].seal_index];
  if (reference.seen && e2e::counter_of(frame) == reference.last) {
    return RxStatus::kRepeatedCounter;
  }
  for (const Held& h : held_) {
    if (h.used && same_frame(h.frame, frame)) {
      return RxStatus::kRepeatedCounter;
    }
  }
  Held& slot = held_[next_slot_];
  if (slot.used) {
    ++counters_.unsealed;  // the oldest held frame: no seal came for it in time
  }
  slot.frame = frame;
  slot.message = static_cast<std::uint8_t>(message);
  slot.used = true;
  next_slot_ = (next_slot_ + 1) % kStageCapacity;
  return RxStatus::kPending;
}

RxStatus RxChecker::check_seal(std::size_t seal, const CanFrame& frame) {
  const std::uint8_t counter = e2e::counter_of(frame);
  const Reference& reference = references_[seal];
  if (reference.seen && counter == reference.last) {
    return RxStatus::kRepeatedCounter;
  }
  const std::uint64_t word = bits::load(frame);
  const auto members = static_cast<std::uint16_t>(bits::extract(word, 16, 16));
  const auto digest = static_cast<std::uint32_t>(bits::extract(word, 32, 32));
  if (find_group(seal, frame, members, digest, counter) != Match::kUnique) {
    return RxStatus::kBadSeal;
  }
  Candidate& candidate = candidates_[seal];
  bool accept = !reference.seen;
  if (!accept) {
    const std::uint8_t gap = e2e::counter_delta(reference.last, counter);
    accept = gap >= 1 && gap <= kMaxSealGap;
  }
  if (!accept && candidate.valid && e2e::counter_delta(candidate.counter, counter) == 1) {
    accept = true;  // the second consecutive seal of a new stream: the peer restarted
  }
  if (!accept) {
    candidate.counter = counter;
    candidate.valid = true;
    return RxStatus::kSkippedCounter;
  }
  commit(seal, members, counter);
  return RxStatus::kOk;
}

RxChecker::Match RxChecker::find_group(std::size_t seal, const CanFrame& seal_frame,
                                       std::uint16_t members, std::uint32_t digest,
                                       std::uint8_t counter) {
  // The held frames of each member the seal names, with its counter, as runs in one list.
  std::array<std::uint8_t, kStageCapacity> slots{};
  std::array<std::uint8_t, seal::kMaxMembers> position{};
  std::array<std::uint8_t, seal::kMaxMembers> first{};
  std::array<std::uint8_t, seal::kMaxMembers> count{};
  std::size_t listed = 0;
  std::size_t named = 0;
  std::uint32_t choices = 1;
  for (std::size_t p = 0; p < seal::kMaxMembers; ++p) {
    if (((members >> p) & 1u) == 0) {
      continue;
    }
    position[named] = static_cast<std::uint8_t>(p);
    first[named] = static_cast<std::uint8_t>(listed);
    for (std::size_t s = 0; s < kStageCapacity; ++s) {
      const seal::Place place = seal::kPlaces[held_[s].message];
      if (held_[s].used && place.seal_index == seal && place.position == p &&
          e2e::counter_of(held_[s].frame) == counter) {
        slots[listed++] = static_cast<std::uint8_t>(s);
      }
    }
    count[named] = static_cast<std::uint8_t>(listed - first[named]);
    if (count[named] == 0) {
      return Match::kNone;  // a member of the group never arrived (or fell out)
    }
    choices *= count[named];
    if (choices > kMaxChoices) {
      return Match::kAmbiguous;
    }
    ++named;
  }
  // Every choice in turn (mixed radix, the last member fastest); the CRC register before
  // each member is kept, so a change recomputes only from the member that changed.
  std::array<std::uint8_t, seal::kMaxMembers> digit{};
  std::array<std::uint32_t, seal::kMaxMembers + 1> state{};
  state[0] = seal::digest_start(seal_frame);
  std::size_t valid = 0;  // state[0..valid] belong to the current choice
  std::uint32_t matches = 0;
  for (std::uint32_t choice = 0; choice < choices; ++choice) {
    for (std::size_t k = valid; k < named; ++k) {
      state[k + 1] = seal::digest_add(state[k], held_[slots[first[k] + digit[k]]].frame);
    }
    if (seal::digest_finish(state[named]) == digest) {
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

void RxChecker::commit(std::size_t seal, std::uint16_t members, std::uint8_t counter) {
  for (std::size_t p = 0; p < seal::kMaxMembers; ++p) {
    if (((members >> p) & 1u) == 0) {
      continue;
    }
    Held& h = held_[chosen_[p]];
    committed_[committed_count_++] = h.frame;
    h.used = false;
    ++counters_.accepted;
  }
  // What else was held for this group is a stranger's, or left from a lost group.
  for (Held& h : held_) {
    if (h.used && seal::kPlaces[h.message].seal_index == seal) {
      h.used = false;
      ++counters_.unsealed;
    }
  }
  references_[seal] = {counter, true};
  candidates_[seal] = {};
  ++counters_.accepted;
}

std::size_t RxChecker::held() const {
  std::size_t n = 0;
  for (const Held& h : held_) {
    n += h.used ? 1u : 0u;
  }
  return n;
}

void RxChecker::resynchronise() {
  for (Held& h : held_) {
    if (h.used) {
      h.used = false;
      ++counters_.unsealed;
    }
  }
  references_ = {};
  candidates_ = {};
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
