// Key rotation on the wire (issue 13 part 2; docs/protocol.md "Missions", docs/security.md
// "Keys"): the operator sends the node's next bus key wrapped under the current one (AES
// key wrap, RFC 3394) over the mission transfer, sealed like every request
// (transfer_auth.hpp) under the current key and its id.
//
//   request:  0  service = 0x03   1  the new key's id (the node's id + 1, modulo 256)
//             2  the new key wrapped under the current key (24 bytes)
//   answer:   0  service = 0x83   1  result (KeyChangeResult)   2  the key id the node
//                                                                  holds now
//
// The answer is sealed under the key the request came under (the old one): the operator
// checks it with the key it sent with, then uses the new one. The node stores the new key
// before it answers and uses it from the next frame on.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

#include "firmware/crypto/key_wrap.hpp"
#include "hal/key_store.hpp"

namespace auv::protocol::mission {

inline constexpr std::uint8_t kServiceKeyChange = 0x03;
inline constexpr std::uint8_t kServiceKeyAnswer = 0x83;
inline constexpr std::size_t kWrappedKeyBytes = hal::kBusKeyBytes + crypto::kKeyWrapBlockBytes;
inline constexpr std::size_t kKeyChangeBytes = 2 + kWrappedKeyBytes;  // 26
inline constexpr std::size_t kKeyAnswerBytes = 3;

enum class KeyChangeResult : std::uint8_t {
  kOk = 0,
  kBadLength = 1,    ///< the request is not 26 bytes
  kBadId = 2,        ///< the new id is not the node's next one
  kBadWrap = 3,      ///< the unwrap's integrity check failed (not wrapped under this key)
  kWeakKey = 4,      ///< the new key is all zero bytes (what an erased or zeroed page reads)
  kStoreFailed = 5,  ///< the node could not store it: it keeps the current key
  kBusy = 6,         ///< not in IDLE: keys change only between runs
};

[[nodiscard]] std::string_view to_string(KeyChangeResult result);

struct KeyChangeRequest {
  std::uint8_t new_id = 0;
  std::array<std::uint8_t, kWrappedKeyBytes> wrapped{};
};

[[nodiscard]] std::array<std::uint8_t, kKeyChangeBytes> encode_key_change(
    const KeyChangeRequest& request);
/// nullopt when bytes are not a key change of the right length.
[[nodiscard]] std::optional<KeyChangeRequest> decode_key_change(
    std::span<const std::uint8_t> bytes);

struct KeyAnswer {
  KeyChangeResult result = KeyChangeResult::kOk;
  std::uint8_t key_id = 0;  ///< the id of the key the node holds after the request
  friend bool operator==(const KeyAnswer&, const KeyAnswer&) = default;
};

[[nodiscard]] std::array<std::uint8_t, kKeyAnswerBytes> encode_key_answer(const KeyAnswer& answer);
/// nullopt when bytes are not a key answer.
[[nodiscard]] std::optional<KeyAnswer> decode_key_answer(std::span<const std::uint8_t> bytes);

}  // namespace auv::protocol::mission
