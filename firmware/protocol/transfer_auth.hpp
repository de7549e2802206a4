// The mission transfer's authentication (issue 13 part 2; docs/security.md, "Missions"):
// every ISO-TP message of the transfer carries a tag under the bus key, so a stranger can
// neither upload nor read back a mission, nor make the operator believe an answer the node
// did not give, and a recording of an earlier transfer is refused.
//
//   request (operator -> node, 0x600):  message | key id (u8) | freshness value (u32 LE) |
//                                        tag (8 bytes)
//     tag = AES-128-CMAC(key, 0x00 0x06 | key id | value | message), the first 8 bytes
//   answer (node -> operator, 0x608):   answer | tag (8 bytes)
//     tag = AES-128-CMAC(key, 0x08 0x06 | the request's value | answer), the first 8 bytes
//
// The request's value is the operator's transfer stream: one more per request, never
// repeated (stored before use); the node takes a request only when its tag holds and its
// value is above the last one it took (stored before it acts). An answer is bound to its
// request by the request's value, so it needs no freshness of its own: a recorded answer
// carries another value. The node answers only requests whose tag holds and whose value
// is fresh (a stranger's request, or a replayed one, gets nothing: counted). The key id
// names the key the request is sealed under (protocol/key_ring.hpp): a request under
// another id than the node's is not checked at all (an operator with an old key file, or a
// stranger: counted apart, no answer).
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>

#include "firmware/crypto/cmac.hpp"
#include "hal/freshness_store.hpp"

namespace auv::protocol::mission {

inline constexpr std::size_t kTransferTagBytes = 8;
inline constexpr std::size_t kRequestTrailerBytes = 1 + 4 + kTransferTagBytes;
inline constexpr std::size_t kAnswerTrailerBytes = kTransferTagBytes;
/// The freshness store's slot of the transfer stream (slots 0-2: the seals' streams).
inline constexpr std::size_t kTransferFreshnessSlot = 3;

/// Appends the key id, `value` and the tag to the request in buffer[0, length); returns the
/// new length (0 when the buffer has no room for the trailer).
[[nodiscard]] std::size_t seal_request(const crypto::CmacKey& key, std::uint8_t key_id,
                                       std::uint32_t value, std::span<std::uint8_t> buffer,
                                       std::size_t length);

enum class RequestStatus : std::uint8_t {
  kOk = 0,
  kForged,      ///< too short, or the tag does not hold
  kUnknownKey,  ///< sealed under another key id than `key_id` (not checked further)
};
struct OpenedRequest {
  RequestStatus status = RequestStatus::kForged;
  std::uint8_t key_id = 0;  ///< the id the request names (when it is long enough)
  std::uint32_t value = 0;
  std::span<const std::uint8_t> message;  ///< the request without its trailer (kOk)
};
/// The request inside `bytes`, checked under `key`, the key of id `key_id`.
[[nodiscard]] OpenedRequest open_request(const crypto::CmacKey& key, std::uint8_t key_id,
                                         std::span<const std::uint8_t> bytes);

/// Appends the tag of an answer to the request of `request_value`; returns the new length
/// (0 when there is no room).
[[nodiscard]] std::size_t seal_answer(const crypto::CmacKey& key, std::uint32_t request_value,
                                      std::span<std::uint8_t> buffer, std::size_t length);

/// The answer inside `bytes` when its tag holds for the request of `request_value`.
[[nodiscard]] std::optional<std::span<const std::uint8_t>> open_answer(
    const crypto::CmacKey& key, std::uint32_t request_value, std::span<const std::uint8_t> bytes);

/// The node's side of the transfer stream: the last value taken, from the store.
class TransferFreshness {
 public:
  /// Contract: store outlives this.
  explicit TransferFreshness(hal::FreshnessStore& store);
  /// Takes `value` when it is above the last one taken and could be stored first; false:
  /// a replay, a stale request, or a store that failed (never taken).
  [[nodiscard]] bool take(std::uint32_t value);
  [[nodiscard]] std::uint32_t last() const { return last_; }
  [[nodiscard]] bool usable() const { return usable_; }

 private:
  hal::FreshnessStore& store_;
  std::uint32_t last_ = 0;
  bool usable_ = false;  ///< the store could be read (or held nothing yet)
};

/// The operator's side: the next value, stored before it is used (nullopt: the store failed,
/// or the stream is spent).
[[nodiscard]] std::optional<std::uint32_t> next_transfer_value(hal::FreshnessStore& store);

}  // namespace auv::protocol::mission
