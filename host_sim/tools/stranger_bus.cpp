// The in-process stranger's bus, and the bits a frame takes on the wire.
#include "host_sim/tools/stranger_bus.hpp"

#include <algorithm>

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

StrangerBus::StrangerBus(hal::CanBus& inner, Stranger& stranger, Timing timing)
    : inner_(inner), stranger_(stranger), timing_(timing) {
  new_tick();  // the session before the first SYNC
  stats_.ticks = 0;
}

void StrangerBus::new_tick() {
  while (released_ < tick_.size()) {  // what is left of the last tick goes first
    put(tick_[released_++]);
  }
  tick_ = stranger_.next_tick();
  released_ = 0;
  last_exchanged_ = std::max<std::uint32_t>(exchanged_, 1);
  exchanged_ = 0;
  ++stats_.ticks;
}

void StrangerBus::release() {
  ++exchanged_;
  const std::size_t left = tick_.size() - released_;
  const std::uint32_t to_come = last_exchanged_ > exchanged_ ? last_exchanged_ - exchanged_ : 1;
  const std::size_t now = timing_ == Timing::kBurst ? left : (left + to_come - 1) / to_come;
  for (std::size_t i = 0; i < now && released_ < tick_.size(); ++i) {
    put(tick_[released_++]);
  }
}

void StrangerBus::put(const p::CanFrame& frame) {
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

hal::IoStatus StrangerBus::send(const hal::CanFrame& frame) {
  stranger_.observe(frame);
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

hal::IoStatus StrangerBus::receive(hal::CanFrame& frame, hal::Micros deadline_us) {
  if (!to_simulator_.empty()) {
    frame = to_simulator_.front();
    to_simulator_.pop_front();
    return hal::IoStatus::kOk;
  }
  const hal::IoStatus status = inner_.receive(frame, deadline_us);
  if (status == hal::IoStatus::kOk) {
    stranger_.observe(frame);
    release();  // after this frame: the simulator reads it first
  }
  return status;
}

hal::IoStatus StrangerBus::set_filters(std::span<const hal::CanFilter> filters) {
  filters_.assign(filters.begin(), filters.end());
  return inner_.set_filters(filters);
}

}  // namespace auv::sim
