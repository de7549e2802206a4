// firmware/crypto against OpenSSL's libcrypto (an independent implementation) for random
// keys and messages: AES-128 blocks both ways, AES-CMAC of every length 0..80, key wrap of
// 128-, 192- and 256-bit keys.
#include <openssl/evp.h>
#include <openssl/params.h>

#include <array>
#include <cstdint>
#include <random>
#include <vector>

#include "firmware/crypto/aes128.hpp"
#include "firmware/crypto/cmac.hpp"
#include "firmware/crypto/key_wrap.hpp"

// CppUTest last: its leak-detection macros redefine new.
#include <CppUTest/TestHarness.h>

using namespace auv::crypto;

namespace {

std::mt19937 rng(20261219);

template <std::size_t N>
std::array<std::uint8_t, N> random_bytes() {
  std::array<std::uint8_t, N> a{};
  for (auto& b : a) {
    b = static_cast<std::uint8_t>(rng());
  }
  return a;
}

std::vector<std::uint8_t> random_vector(std::size_t n) {
  std::vector<std::uint8_t> v(n);
  for (auto& b : v) {
    b = static_cast<std::uint8_t>(rng());
  }
  return v;
}

AesBlock openssl_encrypt(const Aes128Key& key, const AesBlock& in) {
  EVP_CIPHER_CTX* ctx = EVP_CIPHER_CTX_new();
  CHECK(ctx != nullptr);
  AesBlock out{};
  int len = 0;
  CHECK_EQUAL(1, EVP_EncryptInit_ex(ctx, EVP_aes_128_ecb(), nullptr, key.data(), nullptr));
  EVP_CIPHER_CTX_set_padding(ctx, 0);
  CHECK_EQUAL(1, EVP_EncryptUpdate(ctx, out.data(), &len, in.data(), int(in.size())));
  CHECK_EQUAL(16, len);
  EVP_CIPHER_CTX_free(ctx);
  return out;
}

AesBlock openssl_cmac(const Aes128Key& key, const std::vector<std::uint8_t>& message) {
  EVP_MAC* mac = EVP_MAC_fetch(nullptr, "CMAC", nullptr);
  CHECK(mac != nullptr);
  EVP_MAC_CTX* ctx = EVP_MAC_CTX_new(mac);
  char cipher_name[] = "AES-128-CBC";
  const OSSL_PARAM params[] = {OSSL_PARAM_construct_utf8_string("cipher", cipher_name, 0),
                               OSSL_PARAM_construct_end()};
  CHECK_EQUAL(1, EVP_MAC_init(ctx, key.data(), key.size(), params));
  CHECK_EQUAL(1, EVP_MAC_update(ctx, message.data(), message.size()));
  AesBlock tag{};
  std::size_t len = 0;
  CHECK_EQUAL(1, EVP_MAC_final(ctx, tag.data(), &len, tag.size()));
  CHECK_EQUAL(16u, len);
  EVP_MAC_CTX_free(ctx);
  EVP_MAC_free(mac);
  return tag;
}

std::vector<std::uint8_t> openssl_wrap(const Aes128Key& kek, const std::vector<std::uint8_t>& key) {
  EVP_CIPHER_CTX* ctx = EVP_CIPHER_CTX_new();
  EVP_CIPHER_CTX_set_flags(ctx, EVP_CIPHER_CTX_FLAG_WRAP_ALLOW);
  CHECK_EQUAL(1, EVP_EncryptInit_ex(ctx, EVP_aes_128_wrap(), nullptr, kek.data(), nullptr));
  std::vector<std::uint8_t> out(key.size() + 8);
  int len = 0;
  CHECK_EQUAL(1, EVP_EncryptUpdate(ctx, out.data(), &len, key.data(), int(key.size())));
  CHECK_EQUAL(int(out.size()), len);
  EVP_CIPHER_CTX_free(ctx);
  return out;
}

}  // namespace

TEST_GROUP(OpenSslCrossCheck){};

TEST(OpenSslCrossCheck, Aes128BlocksForRandomKeysAndDataBothWays) {
  for (int k = 0; k < 200; ++k) {
    const Aes128Key key = random_bytes<16>();
    const AesBlock plain = random_bytes<16>();
    const Aes128 aes(key);
    const AesBlock ours = aes.encrypt(plain);
    const AesBlock theirs = openssl_encrypt(key, plain);
    MEMCMP_EQUAL(theirs.data(), ours.data(), 16);
    const AesBlock back = aes.decrypt(ours);
    MEMCMP_EQUAL(plain.data(), back.data(), 16);
  }
}

TEST(OpenSslCrossCheck, CmacForRandomKeysAndEveryLengthUpTo80Bytes) {
  for (std::size_t n = 0; n <= 80; ++n) {
    for (int k = 0; k < 4; ++k) {
      const Aes128Key key = random_bytes<16>();
      const std::vector<std::uint8_t> message = random_vector(n);
      const AesBlock ours = aes_cmac(CmacKey(key), message);
      const AesBlock theirs = openssl_cmac(key, message);
      MEMCMP_EQUAL(theirs.data(), ours.data(), 16);
    }
  }
}

TEST(OpenSslCrossCheck, KeyWrapOf128192And256BitKeysAndBack) {
  for (std::size_t bytes : {16u, 24u, 32u}) {
    for (int k = 0; k < 20; ++k) {
      const Aes128Key kek = random_bytes<16>();
      const std::vector<std::uint8_t> key = random_vector(bytes);
      std::vector<std::uint8_t> ours(bytes + 8);
      const Aes128 aes(kek);
      CHECK(aes_key_wrap(aes, key, ours) == KeyWrapStatus::kOk);
      const std::vector<std::uint8_t> theirs = openssl_wrap(kek, key);
      MEMCMP_EQUAL(theirs.data(), ours.data(), ours.size());
      std::vector<std::uint8_t> back(bytes);
      CHECK(aes_key_unwrap(aes, ours, back) == KeyWrapStatus::kOk);
      MEMCMP_EQUAL(key.data(), back.data(), bytes);
    }
  }
}
