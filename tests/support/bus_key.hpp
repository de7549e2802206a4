// A bus key for tests (both ends of a test bus in one process), and a second one for the
// tests of the wrong key. Test builds only: a vehicle reads its key from its key file or
// flash section (docs/security.md).
#pragma once

#include "firmware/crypto/cmac.hpp"
#include "firmware/protocol/key_ring.hpp"
#include "hal/loopback/ram_key_store.hpp"

namespace auv::test {

inline constexpr crypto::Aes128Key kTestBusKeyBytes{0x41, 0x55, 0x56, 0x2d, 0x74, 0x65, 0x73, 0x74,
                                                    0x2d, 0x62, 0x75, 0x73, 0x2d, 0x6b, 0x65, 0x79};
inline constexpr crypto::Aes128Key kOtherBusKeyBytes{
    0x6f, 0x74, 0x68, 0x65, 0x72, 0x2d, 0x6b, 0x65, 0x79, 0x2d, 0x6e, 0x6f, 0x74, 0x2d, 0x69, 0x74};

/// The test bus key, expanded once.
[[nodiscard]] inline const crypto::CmacKey& test_bus_key() {
  static const crypto::CmacKey key(kTestBusKeyBytes);
  return key;
}

/// A node's key ring on the test key (id 0), with the RAM store a rotation writes to.
struct TestKeys {
  hal::RamKeyStore store{};
  protocol::KeyRing ring{kTestBusKeyBytes, 0, store};
};

}  // namespace auv::test
