// Garbage frames.
#include "host_sim/tools/bus_garbage.hpp"

#include <algorithm>
#include <bit>

#include "firmware/protocol/bits.hpp"
#include "firmware/protocol/e2e.hpp"
#include "firmware/protocol/table.hpp"

namespace auv::sim {
namespace {

namespace p = protocol;

}  // namespace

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

}  // namespace auv::sim
