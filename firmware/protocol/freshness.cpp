// Freshness values: rebuilding, and what is persisted when (freshness.hpp).
#include "firmware/protocol/freshness.hpp"

namespace auv::protocol::freshness {

std::optional<std::uint32_t> rebuild(std::uint32_t last, std::uint32_t sent) {
  // Steps from last to the next value with those low bits: 1..2^kSentBits.
  const std::uint32_t ahead = ((sent - last - 1u) & kSentMask) + 1u;
  if (ahead > kWindow || last > kLastValue || kLastValue - last < ahead) {
    return std::nullopt;
  }
  return last + ahead;
}

void SenderFreshness::resume(std::optional<std::uint32_t> stored) {
  next_ = stored.value_or(1u);
  reserve_ = next_;  // a reserve above next_ must be stored before it is sent
  resumed_ = true;
  sync_due_ = true;
}

std::optional<std::uint32_t> SenderFreshness::due_write() const {
  if (!resumed_ || next_ < reserve_ || exhausted()) {
    return std::nullopt;
  }
  return next_ + kSenderReserve;  // no overflow: next_ <= kLastValue
}

void SenderFreshness::written(std::uint32_t reserve) {
  reserve_ = reserve;
}

bool SenderFreshness::ready() const {
  return resumed_ && !exhausted() && next_ < reserve_;
}

std::uint32_t SenderFreshness::take() {
  return next_++;
}

void SenderFreshness::raise_above(std::uint32_t floor) {
  if (floor >= next_) {
    next_ = floor < kLastValue ? floor + 1u : kLastValue + 1u;
  }
  sync_due_ = true;
}

void ReceiverFreshness::resume(std::optional<std::uint32_t> stored) {
  history_ = stored.has_value() && *stored <= kLastValue;
  floor_ = history_ ? *stored : 0u;
  // Everything accepted before the boot was below floor + stride.
  last_ = history_ ? floor_ + kReceiverStride - 1u : 0u;
  rebooted_ = history_;
  behind_ = false;
}

std::optional<std::uint32_t> ReceiverFreshness::value_of(std::uint32_t sent) const {
  return rebuild(last_, sent & kSentMask);
}

bool ReceiverFreshness::sync_usable(std::uint32_t value, std::uint32_t sent) const {
  return value > last_ && value <= kLastValue && (value & kSentMask) == (sent & kSentMask);
}

std::optional<std::uint32_t> ReceiverFreshness::due_write(std::uint32_t value) const {
  if (history_ && value - floor_ < kReceiverStride) {
    return std::nullopt;
  }
  return value;
}

void ReceiverFreshness::written(std::uint32_t floor) {
  floor_ = floor;
  history_ = true;
}

void ReceiverFreshness::accept(std::uint32_t value) {
  last_ = value;
  rebooted_ = false;
  behind_ = false;
}

std::optional<std::uint32_t> ReceiverFreshness::request() const {
  if (!rebooted_ && !behind_) {
    return std::nullopt;
  }
  return last_;
}

}  // namespace auv::protocol::freshness
