// The bus key in use and its id (issue 13 part 2, key rotation; docs/security.md, "Keys").
// Every seal and transfer tag of a side is made and checked under key(): the receivers and
// senders hold a reference to it, so a replace() is seen by all of them at the next frame.
// The id counts the keys a vehicle has had (0: the provisioned one; a rotation takes the
// next, modulo 256) and travels in every transfer request, so that a node can tell an
// operator who holds another key from a forgery.
#pragma once

#include <cstdint>
#include <span>

#include "firmware/crypto/cmac.hpp"
#include "hal/key_store.hpp"

namespace auv::protocol {

class KeyRing {
 public:
  /// Contract: store outlives the ring.
  KeyRing(std::span<const std::uint8_t, hal::kBusKeyBytes> key, std::uint8_t id,
          hal::KeyStore& store);
  KeyRing(const KeyRing&) = delete;
  KeyRing& operator=(const KeyRing&) = delete;

  [[nodiscard]] const crypto::CmacKey& key() const { return key_; }
  [[nodiscard]] std::uint8_t id() const { return id_; }
  /// The id a rotation must take: the next one.
  [[nodiscard]] std::uint8_t next_id() const { return static_cast<std::uint8_t>(id_ + 1u); }

  /// A rotation in two steps, so that what must go out under the old key (the answer to
  /// the request that brought the new one) is sealed between them: store() makes `next`
  /// the key that survives a reboot (false: the store failed, nothing changed), use()
  /// then makes it the key in use. Call use() with what store() took, at once.
  [[nodiscard]] bool store(std::span<const std::uint8_t, hal::kBusKeyBytes> next, std::uint8_t id);
  void use(std::span<const std::uint8_t, hal::kBusKeyBytes> next, std::uint8_t id);

 private:
  crypto::CmacKey key_;
  std::uint8_t id_ = 0;
  hal::KeyStore& store_;
};

}  // namespace auv::protocol
