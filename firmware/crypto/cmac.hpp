// AES-128-CMAC (NIST SP 800-38B, RFC 4493): the tag the bus authentication truncates (issue
// 13 part 2), one shot or streamed, and a constant-time comparison of tags.
//
//   const CmacKey key(key_bytes);            // the cipher and the subkeys K1, K2, once
//   CmacStream mac(key);
//   mac.absorb(header); mac.absorb(frame);   // any split gives the tag of the whole
//   CmacStream branch = mac;                 // a copy goes on from the same prefix
//   const AesBlock tag = mac.finish();
//
// A stream is a value (the chaining block, the pending bytes): a receiver trying several
// choices of frames keeps the state before each one and recomputes only from a change.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include "firmware/crypto/aes128.hpp"

namespace auv::crypto {

/// The key of a CMAC: the expanded cipher and the subkeys of RFC 4493 section 2.3.
class CmacKey {
 public:
  explicit CmacKey(std::span<const std::uint8_t, kAes128KeyBytes> key);
  [[nodiscard]] const Aes128& cipher() const { return cipher_; }
  [[nodiscard]] const AesBlock& k1() const { return k1_; }
  [[nodiscard]] const AesBlock& k2() const { return k2_; }

 private:
  Aes128 cipher_;
  AesBlock k1_{};
  AesBlock k2_{};
};

/// A CMAC over bytes given in pieces. Contract: `key` outlives the stream and its copies; a
/// default-made stream (a place in an array) is assigned a keyed one before it is used.
class CmacStream {
 public:
  CmacStream() = default;
  explicit CmacStream(const CmacKey& key) : key_(&key) {}
  void absorb(std::span<const std::uint8_t> bytes);
  /// The tag of everything absorbed (the stream itself is unchanged).
  [[nodiscard]] AesBlock finish() const;

 private:
  const CmacKey* key_ = nullptr;
  AesBlock chain_{};    ///< X of RFC 4493 after the blocks processed
  AesBlock pending_{};  ///< bytes not processed yet: the last block waits for its subkey
  std::size_t pending_size_ = 0;
};

/// The full 128-bit CMAC of `message` (any length, 0 included) (RFC 4493 section 2.4).
/// Callers truncate it to its leading bytes (SP 800-38B section 5.5).
[[nodiscard]] AesBlock aes_cmac(const CmacKey& key, std::span<const std::uint8_t> message);

/// True when `a` and `b` hold the same bytes; the time depends on the length only.
[[nodiscard]] bool equal_constant_time(std::span<const std::uint8_t> a,
                                       std::span<const std::uint8_t> b);

}  // namespace auv::crypto
