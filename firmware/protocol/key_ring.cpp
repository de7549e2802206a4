// The bus key in use.
#include "firmware/protocol/key_ring.hpp"

namespace auv::protocol {

KeyRing::KeyRing(std::span<const std::uint8_t, hal::kBusKeyBytes> key, std::uint8_t id,
                 hal::KeyStore& store)
    : key_(key), id_(id), store_(store) {}

bool KeyRing::store(std::span<const std::uint8_t, hal::kBusKeyBytes> next, std::uint8_t id) {
  return store_.store(next, id) == hal::KeyStoreStatus::kOk;
}

void KeyRing::use(std::span<const std::uint8_t, hal::kBusKeyBytes> next, std::uint8_t id) {
  key_ = crypto::CmacKey(next);
  id_ = id;
}

}  // namespace auv::protocol
