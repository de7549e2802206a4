// Garbage frames, their bits on the wire, and the in-process stranger.
#include "host_sim/tools/bus_garbage.hpp"

#include <algorithm>
#include <bit>

#include "firmware/protocol/bits.hpp"
#include "firmware/protocol/e2e.hpp"
#include "firmware/protocol/table.hpp"

namespace auv::sim {
namespace {

namespace p = protocol;

std::uint16_t crc15(const std::vector<std::uint8_t>& bits) {
  std::uint16_t crc = 0;
  for (const std::uint8_t bit : bits) {
    const bool next = (bit ^ ((crc >> 14) & 1u)) != 0;
    crc = static_cast<std::uint16_t>((crc << 1) & 0x7FFFu);
    if (next) {
      crc = static_cast<std::uint16_t>(crc ^ 0x4599u);
    }
  }
  return crc;
}

}  // namespace

std::uint32_t frame_bits_on_wire(const p::CanFrame& frame) {
  const std::uint8_t dlc = frame.dlc < p::kMaxDlc ? frame.dlc : p::kMaxDlc;
  std::vector<std::uint8_t> bits;
  bits.reserve(34 + 8 * dlc);
  const auto put = [&bits](std::uint32_t value, int count) {
    for (int i = count - 1; i >= 0; --i) {
      bits.push_back(static_cast<std::uint8_t>((value >> i) & 1u));
    }
  };
  put(0, 1);  // SOF
  put(frame.id & p::kMaxStandardId, 11);
  put(0, 3);  // RTR, IDE, r0
  put(dlc, 4);
  for (std::uint8_t i = 0; i < dlc; ++i) {
    put(frame.data[i], 8);
  }
  put(crc15(bits), 15);
  // A stuff bit after every five equal bits; it starts the next run.
  std::uint32_t stuffed = 0;
  int run = 0;
  int last = -1;
  for (const std::uint8_t bit : bits) {
    if (bit == last) {
      ++run;
    } else {
      run = 1;
      last = bit;
    }
    if (run == 5) {
      ++stuffed;
      run = 1;
      last = 1 - bit;
    }
  }
  return 47u + 8u * dlc + stuffed;
}

GarbageSource::GarbageSource(std::uint64_t seed, GarbageMix mix, std::span<const std::uint16_t> ids)
    : rng_(seed), mix_(mix), ids_(ids.begin(), ids.end()) {
  if (ids_.empty()) {
    for (const p::Message& m : p::kMessages) {
      ids_.push_back(m.id);
    }
  }
}

p::CanFrame GarbageSource::random_bytes(std::uint32_t id, std::uint8_t dlc) {
  p::CanFrame f{id, dlc, {}};
  std::uniform_int_distribution<int> byte(0, 255);
  for (auto& b : f.data) {
    b = static_cast<std::uint8_t>(byte(rng_));
  }
  return f;
}

p::CanFrame GarbageSource::forged(std::uint16_t id) {
  const p::Message* m = p::find_message(id);
  if (m == nullptr) {  // an id that is not in the table: plain random bytes
    return random_bytes(id, 8);
  }
  p::CanFrame f = random_bytes(id, m->dlc);
  std::uint64_t word = p::bits::load(f);
  for (const p::Signal& s : m->signals) {
    std::uint64_t raw = 0;
    if (s.kind == p::SignalKind::Float32) {
      std::uniform_real_distribution<float> value(-1000.0f, 1000.0f);
      raw = std::bit_cast<std::uint32_t>(value(rng_));
    } else {
      std::uniform_int_distribution<std::int64_t> value(p::raw_min(s), p::raw_max(s));
      raw = static_cast<std::uint64_t>(value(rng_)) & p::bits::mask(s.length);
    }
    word = p::bits::insert(word, s.start_bit, s.length, raw);
  }
  p::bits::store(word, f);
  std::uniform_int_distribution<int> counter(0, 15);
  p::e2e::protect(f, static_cast<std::uint8_t>(counter(rng_)));
  return f;
}

p::CanFrame GarbageSource::next() {
  std::uniform_real_distribution<double> kind(0.0, 1.0);
  std::uniform_int_distribution<std::size_t> pick(0, ids_.size() - 1);
  std::uniform_int_distribution<int> dlc(0, 8);
  const double k = kind(rng_);
  if (k < mix_.forged) {
    return forged(ids_[pick(rng_)]);
  }
  if (k < mix_.forged + mix_.protocol_id) {
    return random_bytes(ids_[pick(rng_)], static_cast<std::uint8_t>(dlc(rng_)));
  }
  std::uniform_int_distribution<std::uint32_t> any(0, p::kMaxStandardId);
  return random_bytes(any(rng_), static_cast<std::uint8_t>(dlc(rng_)));
}

std::vector<p::CanFrame> garbage_for_one_tick(GarbageSource& source, double load,
                                              std::uint32_t bitrate_bps) {
  const double budget_bits = load * static_cast<double>(bitrate_bps) * 0.1;
  std::vector<p::CanFrame> frames;
  double bits = 0.0;
  while (bits < budget_bits) {
    frames.push_back(source.next());
    bits += frame_bits_on_wire(frames.back());
  }
  return frames;
}

GarbageBus::GarbageBus(hal::CanBus& inner, GarbageSource source, double load,
                       std::uint32_t bitrate_bps, Timing timing)
    : inner_(inner),
      source_(std::move(source)),
      load_(load),
      bitrate_bps_(bitrate_bps),
      timing_(timing) {
  new_tick();  // the session before the first SYNC
  stats_.ticks = 0;
}

void GarbageBus::new_tick() {
  while (released_ < tick_.size()) {  // what is left of the last tick goes first
    put(tick_[released_++]);
  }
  tick_ = garbage_for_one_tick(source_, load_, bitrate_bps_);
  released_ = 0;
  last_exchanged_ = std::max<std::uint32_t>(exchanged_, 1);
  exchanged_ = 0;
  ++stats_.ticks;
}

void GarbageBus::release() {
  ++exchanged_;
  const std::size_t left = tick_.size() - released_;
  const std::uint32_t to_come = last_exchanged_ > exchanged_ ? last_exchanged_ - exchanged_ : 1;
  const std::size_t now = timing_ == Timing::kBurst ? left : (left + to_come - 1) / to_come;
  for (std::size_t i = 0; i < now && released_ < tick_.size(); ++i) {
    put(tick_[released_++]);
  }
}

void GarbageBus::put(const p::CanFrame& frame) {
  ++stats_.frames;
  stats_.bits += frame_bits_on_wire(frame);
  (void)inner_.send(frame);  // the node's side filters it, as its kernel would
  const bool passes = filters_.empty() ||
                      std::any_of(filters_.begin(), filters_.end(),
                                  [&](const auto& f) { return hal::filter_accepts(f, frame.id); });
  if (passes && frame.id <= p::kMaxStandardId) {
    to_simulator_.push_back(frame);
    ++stats_.to_simulator;
  }
}

hal::IoStatus GarbageBus::send(const hal::CanFrame& frame) {
  if (frame.id == p::ids::kSync) {
    new_tick();
    const hal::IoStatus status = inner_.send(frame);
    if (timing_ == Timing::kBurst) {
      release();  // all of it, between the SYNC and its NAV_SEAL
    }
    return status;
  }
  release();
  return inner_.send(frame);
}

hal::IoStatus GarbageBus::receive(hal::CanFrame& frame, hal::Micros deadline_us) {
  if (!to_simulator_.empty()) {
    frame = to_simulator_.front();
    to_simulator_.pop_front();
    return hal::IoStatus::kOk;
  }
  const hal::IoStatus status = inner_.receive(frame, deadline_us);
  if (status == hal::IoStatus::kOk) {
    release();  // after this frame: the simulator reads it first
  }
  return status;
}

hal::IoStatus GarbageBus::set_filters(std::span<const hal::CanFilter> filters) {
  filters_.assign(filters.begin(), filters.end());
  return inner_.set_filters(filters);
}

}  // namespace auv::sim
