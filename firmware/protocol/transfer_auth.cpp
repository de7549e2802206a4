// The mission transfer's tags and freshness.
#include "firmware/protocol/transfer_auth.hpp"

#include <array>

#include "firmware/protocol/little_endian.hpp"

namespace auv::protocol::mission {
namespace {

using Tag = std::array<std::uint8_t, kTransferTagBytes>;

/// The data ids of the two directions (the CAN ids of the transfer, little-endian).
constexpr std::array<std::uint8_t, 2> kRequestDataId{0x00, 0x06};
constexpr std::array<std::uint8_t, 2> kAnswerDataId{0x08, 0x06};

/// The tag over data_id | prefix | value | message (prefix: the request's key id; none for
/// an answer).
Tag tag_of(const crypto::CmacKey& key, std::span<const std::uint8_t, 2> data_id,
           std::span<const std::uint8_t> prefix, std::uint32_t value,
           std::span<const std::uint8_t> message) {
  crypto::CmacStream mac(key);
  mac.absorb(data_id);
  mac.absorb(prefix);
  std::array<std::uint8_t, 4> v{};
  store_le32(v, 0, value);
  mac.absorb(v);
  mac.absorb(message);
  const crypto::AesBlock full = mac.finish();
  Tag tag{};
  for (std::size_t i = 0; i < tag.size(); ++i) {
    tag[i] = full[i];
  }
  return tag;
}

}  // namespace

std::size_t seal_request(const crypto::CmacKey& key, std::uint8_t key_id, std::uint32_t value,
                         std::span<std::uint8_t> buffer, std::size_t length) {
  if (length > buffer.size() || buffer.size() - length < kRequestTrailerBytes) {
    return 0;
  }
  const std::array<std::uint8_t, 1> id{key_id};
  const Tag tag = tag_of(key, kRequestDataId, id, value, buffer.first(length));
  buffer[length] = key_id;
  store_le32(buffer, length + 1, value);
  for (std::size_t i = 0; i < tag.size(); ++i) {
    buffer[length + 5 + i] = tag[i];
  }
  return length + kRequestTrailerBytes;
}

OpenedRequest open_request(const crypto::CmacKey& key, std::uint8_t key_id,
                           std::span<const std::uint8_t> bytes) {
  OpenedRequest opened;
  if (bytes.size() <= kRequestTrailerBytes) {
    return opened;  // a request has at least its service byte
  }
  const std::size_t n = bytes.size() - kRequestTrailerBytes;
  opened.key_id = bytes[n];
  opened.value = load_le32(bytes, n + 1);
  if (opened.key_id != key_id) {
    opened.status = RequestStatus::kUnknownKey;
    return opened;
  }
  const Tag tag = tag_of(key, kRequestDataId, bytes.subspan(n, 1), opened.value, bytes.first(n));
  if (!crypto::equal_constant_time(tag, bytes.subspan(n + 5, kTransferTagBytes))) {
    return opened;
  }
  opened.status = RequestStatus::kOk;
  opened.message = bytes.first(n);
  return opened;
}

std::size_t seal_answer(const crypto::CmacKey& key, std::uint32_t request_value,
                        std::span<std::uint8_t> buffer, std::size_t length) {
  if (length > buffer.size() || buffer.size() - length < kAnswerTrailerBytes) {
    return 0;
  }
  const Tag tag = tag_of(key, kAnswerDataId, {}, request_value, buffer.first(length));
  for (std::size_t i = 0; i < tag.size(); ++i) {
    buffer[length + i] = tag[i];
  }
  return length + kAnswerTrailerBytes;
}

std::optional<std::span<const std::uint8_t>> open_answer(const crypto::CmacKey& key,
                                                         std::uint32_t request_value,
                                                         std::span<const std::uint8_t> bytes) {
  if (bytes.size() <= kAnswerTrailerBytes) {
    return std::nullopt;
  }
  const std::size_t n = bytes.size() - kAnswerTrailerBytes;
  const Tag tag = tag_of(key, kAnswerDataId, {}, request_value, bytes.first(n));
  if (!crypto::equal_constant_time(tag, bytes.subspan(n))) {
    return std::nullopt;
  }
  return bytes.first(n);
}

TransferFreshness::TransferFreshness(hal::FreshnessStore& store) : store_(store) {
  std::uint64_t stored = 0;
  const hal::FreshnessStatus status = store_.load(kTransferFreshnessSlot, stored);
  if (status == hal::FreshnessStatus::kOk && stored <= 0xFFFFFFFFu) {
    last_ = static_cast<std::uint32_t>(stored);
    usable_ = true;
  } else if (status == hal::FreshnessStatus::kMissing) {
    usable_ = true;
  }
}

bool TransferFreshness::take(std::uint32_t value) {
  if (!usable_ || value <= last_) {
    return false;
  }
  if (store_.store(kTransferFreshnessSlot, value) != hal::FreshnessStatus::kOk) {
    return false;
  }
  last_ = value;
  return true;
}

std::optional<std::uint32_t> next_transfer_value(hal::FreshnessStore& store) {
  std::uint64_t stored = 0;
  const hal::FreshnessStatus status = store.load(kTransferFreshnessSlot, stored);
  if (status != hal::FreshnessStatus::kOk && status != hal::FreshnessStatus::kMissing) {
    return std::nullopt;
  }
  if (status == hal::FreshnessStatus::kMissing) {
    stored = 0;
  }
  if (stored >= 0xFFFFFFFFu) {
    return std::nullopt;
  }
  const auto value = static_cast<std::uint32_t>(stored + 1);
  if (store.store(kTransferFreshnessSlot, value) != hal::FreshnessStatus::kOk) {
    return std::nullopt;
  }
  return value;
}

}  // namespace auv::protocol::mission
