// AES-128-CMAC (cmac.hpp).
#include "firmware/crypto/cmac.hpp"

namespace auv::crypto {

namespace {

using u8 = std::uint8_t;

/// K << 1 in GF(2^128), reduced by R_128 = 0x87 when the top bit falls out (RFC 4493
/// section 2.3), masked rather than branched.
AesBlock double_block(const AesBlock& in) {
  AesBlock out{};
  for (std::size_t i = 0; i + 1 < kAesBlockBytes; ++i) {
    out[i] = static_cast<u8>(static_cast<u8>(in[i] << 1) | static_cast<u8>(in[i + 1] >> 7));
  }
  const u8 carry = static_cast<u8>(0u - static_cast<unsigned>(in[0] >> 7));
  out[kAesBlockBytes - 1] =
      static_cast<u8>(static_cast<u8>(in[kAesBlockBytes - 1] << 1) ^ (0x87 & carry));
  return out;
}

void xor_into(AesBlock& x, const AesBlock& y) {
  for (std::size_t i = 0; i < kAesBlockBytes; ++i) {
    x[i] = static_cast<u8>(x[i] ^ y[i]);
  }
}

}  // namespace

CmacKey::CmacKey(std::span<const std::uint8_t, kAes128KeyBytes> key) : cipher_(key) {
  k1_ = double_block(cipher_.encrypt(AesBlock{}));
  k2_ = double_block(k1_);
}

void CmacStream::absorb(std::span<const std::uint8_t> bytes) {
  for (const std::uint8_t byte : bytes) {
    // A full pending block is processed only once a byte follows it: the last block of the
    // message takes a subkey (the lengths are public, so this branch leaks nothing).
    if (pending_size_ == kAesBlockBytes) {
      xor_into(chain_, pending_);
      chain_ = key_->cipher().encrypt(chain_);
      pending_size_ = 0;
    }
    pending_[pending_size_++] = byte;
  }
}

AesBlock CmacStream::finish() const {
  // The last block: whole, xor K1; partial or empty, padded with 10...0, xor K2.
  AesBlock last{};
  for (std::size_t i = 0; i < pending_size_; ++i) {
    last[i] = pending_[i];
  }
  const bool whole = pending_size_ == kAesBlockBytes;
  if (!whole) {
    last[pending_size_] = 0x80;
  }
  AesBlock x = chain_;
  xor_into(x, last);
  xor_into(x, whole ? key_->k1() : key_->k2());
  return key_->cipher().encrypt(x);
}

AesBlock aes_cmac(const CmacKey& key, std::span<const std::uint8_t> message) {
  CmacStream stream(key);
  stream.absorb(message);
  return stream.finish();
}

bool equal_constant_time(std::span<const std::uint8_t> a, std::span<const std::uint8_t> b) {
  if (a.size() != b.size()) {
    return false;
  }
  unsigned difference = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    difference |= static_cast<unsigned>(a[i] ^ b[i]);
  }
  return difference == 0;
}

}  // namespace auv::crypto
