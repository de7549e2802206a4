// Instruction counts of firmware/crypto, for callgrind (callgrind_crypto.sh): each
// measured_* function runs kRounds of one job and is the only thing callgrind collects in
// its run (--toggle-collect). The jobs:
//   expand   the AES-128 key expansion (once per key, not per frame)
//   block    one AES-128 block
//   cmac12   AES-CMAC of 12 bytes (a frame's id, 8 payload bytes and a truncated freshness:
//            one verified frame of issue 13's scheme) with the key already expanded
//   cmac96   AES-CMAC of 96 bytes (a seal's group of nine frames, issue 13's scheme)
//   unwrap   unwrapping a 128-bit key (RFC 3394: 12 inverse blocks; once per rotation)
#include <array>
#include <cstdint>
#include <cstdio>
#include <string_view>

#include "firmware/crypto/aes128.hpp"
#include "firmware/crypto/cmac.hpp"
#include "firmware/crypto/key_wrap.hpp"

namespace {

namespace c = auv::crypto;

constexpr int kRounds = 1000;
volatile unsigned g_sink = 0;
const c::Aes128Key kKey{0x2b, 0x7e, 0x15, 0x16, 0x28, 0xae, 0xd2, 0xa6,
                        0xab, 0xf7, 0x15, 0x88, 0x09, 0xcf, 0x4f, 0x3c};

__attribute__((noinline)) void measured_expand() {
  c::Aes128Key key = kKey;
  for (int k = 0; k < kRounds; ++k) {
    key[0] = static_cast<std::uint8_t>(k);
    const c::Aes128 aes(key);
    g_sink = g_sink + aes.encrypt(c::AesBlock{})[0];  // keeps the expansion alive
  }
}

__attribute__((noinline)) void measured_block(const c::Aes128& aes) {
  c::AesBlock block{};
  for (int k = 0; k < kRounds; ++k) {
    block = aes.encrypt(block);
  }
  g_sink = g_sink + block[0];
}

template <std::size_t N>
void cmac_of(const c::CmacKey& key) {
  std::array<std::uint8_t, N> message{};
  for (int k = 0; k < kRounds; ++k) {
    message[N - 1] = static_cast<std::uint8_t>(k);
    g_sink = g_sink + c::aes_cmac(key, message)[0];
  }
}

__attribute__((noinline)) void measured_cmac12(const c::CmacKey& key) {
  cmac_of<12>(key);
}

__attribute__((noinline)) void measured_cmac96(const c::CmacKey& key) {
  cmac_of<96>(key);
}

__attribute__((noinline)) void measured_unwrap(const c::Aes128& aes) {
  std::array<std::uint8_t, 24> wrapped{};
  std::array<std::uint8_t, 16> key{};
  (void)c::aes_key_wrap(aes, kKey, wrapped);
  for (int k = 0; k < kRounds; ++k) {
    g_sink = g_sink + static_cast<unsigned>(c::aes_key_unwrap(aes, wrapped, key));
  }
}

}  // namespace

int main(int argc, char** argv) {
  const std::string_view job = argc > 1 ? argv[1] : "";
  const c::Aes128 aes(kKey);
  const c::CmacKey cmac_key(kKey);
  if (job == "expand") {
    measured_expand();
  } else if (job == "block") {
    measured_block(aes);
  } else if (job == "cmac12") {
    measured_cmac12(cmac_key);
  } else if (job == "cmac96") {
    measured_cmac96(cmac_key);
  } else if (job == "unwrap") {
    measured_unwrap(aes);
  } else {
    std::fprintf(stderr, "usage: crypto_instructions expand|block|cmac12|cmac96|unwrap\n");
    return 2;
  }
  return 0;
}
