// AES key wrap (key_wrap.hpp).
#include "firmware/crypto/key_wrap.hpp"

#include <array>

#include "firmware/crypto/cmac.hpp"

namespace auv::crypto {

namespace {

using u8 = std::uint8_t;
using Half = std::array<u8, kKeyWrapBlockBytes>;

constexpr Half kInitialValue{0xA6, 0xA6, 0xA6, 0xA6, 0xA6, 0xA6, 0xA6, 0xA6};

/// A ^= t, t as a 64-bit big-endian number (RFC 3394 section 2.2.1).
void xor_counter(Half& a, std::uint64_t t) {
  for (std::size_t i = 0; i < kKeyWrapBlockBytes; ++i) {
    a[kKeyWrapBlockBytes - 1 - i] = static_cast<u8>(a[kKeyWrapBlockBytes - 1 - i] ^ (t & 0xffu));
    t >>= 8;
  }
}

/// A | R, the cipher's input (RFC 3394 section 2.2.1).
AesBlock join(const Half& a, const Half& r) {
  AesBlock b{};
  for (std::size_t k = 0; k < kKeyWrapBlockBytes; ++k) {
    b[k] = a[k];
    b[kKeyWrapBlockBytes + k] = r[k];
  }
  return b;
}

/// MSB64 and LSB64 of the cipher's output back into A and R.
void split(const AesBlock& b, Half& a, Half& r) {
  for (std::size_t k = 0; k < kKeyWrapBlockBytes; ++k) {
    a[k] = b[k];
    r[k] = b[kKeyWrapBlockBytes + k];
  }
}

bool valid_blocks(std::size_t key_bytes) {
  return key_bytes % kKeyWrapBlockBytes == 0 && key_bytes >= 2 * kKeyWrapBlockBytes &&
         key_bytes <= kMaxKeyWrapBlocks * kKeyWrapBlockBytes;
}

}  // namespace

KeyWrapStatus aes_key_wrap(const Aes128& kek, std::span<const std::uint8_t> key,
                           std::span<std::uint8_t> out) {
  if (!valid_blocks(key.size()) || out.size() != key.size() + kKeyWrapBlockBytes) {
    return KeyWrapStatus::kBadLength;
  }
  const std::size_t n = key.size() / kKeyWrapBlockBytes;
  Half a = kInitialValue;
  std::array<Half, kMaxKeyWrapBlocks> r{};
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t k = 0; k < kKeyWrapBlockBytes; ++k) {
      r[i][k] = key[i * kKeyWrapBlockBytes + k];
    }
  }
  for (std::uint64_t j = 0; j <= 5; ++j) {
    for (std::size_t i = 0; i < n; ++i) {
      split(kek.encrypt(join(a, r[i])), a, r[i]);
      xor_counter(a, n * j + i + 1);
    }
  }
  for (std::size_t k = 0; k < kKeyWrapBlockBytes; ++k) {
    out[k] = a[k];
  }
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t k = 0; k < kKeyWrapBlockBytes; ++k) {
      out[(i + 1) * kKeyWrapBlockBytes + k] = r[i][k];
    }
  }
  return KeyWrapStatus::kOk;
}

KeyWrapStatus aes_key_unwrap(const Aes128& kek, std::span<const std::uint8_t> wrapped,
                             std::span<std::uint8_t> key) {
  if (wrapped.size() < kKeyWrapBlockBytes || !valid_blocks(wrapped.size() - kKeyWrapBlockBytes) ||
      key.size() != wrapped.size() - kKeyWrapBlockBytes) {
    return KeyWrapStatus::kBadLength;
  }
  const std::size_t n = key.size() / kKeyWrapBlockBytes;
  Half a{};
  std::array<Half, kMaxKeyWrapBlocks> r{};
  for (std::size_t k = 0; k < kKeyWrapBlockBytes; ++k) {
    a[k] = wrapped[k];
  }
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t k = 0; k < kKeyWrapBlockBytes; ++k) {
      r[i][k] = wrapped[(i + 1) * kKeyWrapBlockBytes + k];
    }
  }
  for (std::uint64_t j = 6; j-- > 0;) {
    for (std::size_t i = n; i-- > 0;) {
      xor_counter(a, n * j + i + 1);
      split(kek.decrypt(join(a, r[i])), a, r[i]);
    }
  }
  const bool intact = equal_constant_time(a, kInitialValue);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t k = 0; k < kKeyWrapBlockBytes; ++k) {
      key[i * kKeyWrapBlockBytes + k] = intact ? r[i][k] : u8{0};
    }
  }
  // The unwrapped key lives on in `key` only (volatile: not optimised away).
  for (Half& block : r) {
    volatile u8* p = block.data();
    for (std::size_t k = 0; k < block.size(); ++k) {
      p[k] = 0;
    }
  }
  return intact ? KeyWrapStatus::kOk : KeyWrapStatus::kIntegrity;
}

}  // namespace auv::crypto
