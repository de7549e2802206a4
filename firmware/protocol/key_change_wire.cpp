// Key rotation on the wire.
#include "firmware/protocol/key_change_wire.hpp"

namespace auv::protocol::mission {

std::string_view to_string(KeyChangeResult result) {
  switch (result) {
    case KeyChangeResult::kOk:
      return "key changed";
    case KeyChangeResult::kBadLength:
      return "the key change request has the wrong length";
    case KeyChangeResult::kBadId:
      return "the new key id is not the node's next one";
    case KeyChangeResult::kBadWrap:
      return "the new key was not wrapped under the node's key";
    case KeyChangeResult::kWeakKey:
      return "the new key is all zero";
    case KeyChangeResult::kStoreFailed:
      return "the node could not store the new key and keeps the old one";
    case KeyChangeResult::kBusy:
      return "keys change only in IDLE";
  }
  return "unknown key change result";
}

std::array<std::uint8_t, kKeyChangeBytes> encode_key_change(const KeyChangeRequest& request) {
  std::array<std::uint8_t, kKeyChangeBytes> bytes{};
  bytes[0] = kServiceKeyChange;
  bytes[1] = request.new_id;
  for (std::size_t i = 0; i < request.wrapped.size(); ++i) {
    bytes[2 + i] = request.wrapped[i];
  }
  return bytes;
}

std::optional<KeyChangeRequest> decode_key_change(std::span<const std::uint8_t> bytes) {
  if (bytes.size() != kKeyChangeBytes || bytes[0] != kServiceKeyChange) {
    return std::nullopt;
  }
  KeyChangeRequest request;
  request.new_id = bytes[1];
  for (std::size_t i = 0; i < request.wrapped.size(); ++i) {
    request.wrapped[i] = bytes[2 + i];
  }
  return request;
}

std::array<std::uint8_t, kKeyAnswerBytes> encode_key_answer(const KeyAnswer& answer) {
  return {kServiceKeyAnswer, static_cast<std::uint8_t>(answer.result), answer.key_id};
}

std::optional<KeyAnswer> decode_key_answer(std::span<const std::uint8_t> bytes) {
  if (bytes.size() != kKeyAnswerBytes || bytes[0] != kServiceKeyAnswer ||
      bytes[1] > static_cast<std::uint8_t>(KeyChangeResult::kBusy)) {
    return std::nullopt;
  }
  return KeyAnswer{static_cast<KeyChangeResult>(bytes[1]), bytes[2]};
}

}  // namespace auv::protocol::mission
