// The bus key of a bare-metal image (docs/security.md "Keys"): 16 bytes in a flash page of
// their own (.auv_bus_key in mps2.ld), erased (0xFF) as built and written by
// scripts/provision-key. An image whose key page is erased, or all zero, has no key: it
// never runs the node (no fallback to an unauthenticated bus).
#pragma once

#include <array>
#include <cstdint>

#include "firmware/crypto/aes128.hpp"

namespace auv::app {

/// The key page's contents as the image holds them.
[[nodiscard]] const crypto::Aes128Key& provisioned_bus_key();

/// The page holds a key: neither erased nor zero.
[[nodiscard]] bool is_provisioned(const crypto::Aes128Key& key);

}  // namespace auv::app
