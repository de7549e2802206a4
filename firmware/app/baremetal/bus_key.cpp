// The key page (bus_key.hpp).
#include "firmware/app/baremetal/bus_key.hpp"

namespace auv::app {
namespace {

// Erased flash, as built. volatile reads: the compiler must not fold the erased value into
// the code, since the page is rewritten after the link.
__attribute__((section(".auv_bus_key"), used)) const volatile std::uint8_t kKeyPage[16] = {
    0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF};

}  // namespace

const crypto::Aes128Key& provisioned_bus_key() {
  static crypto::Aes128Key key{};
  for (std::size_t i = 0; i < key.size(); ++i) {
    key[i] = kKeyPage[i];
  }
  return key;
}

bool is_provisioned(const crypto::Aes128Key& key) {
  unsigned all_ones = 0xFFu;
  unsigned any_bit = 0;
  for (const std::uint8_t b : key) {
    all_ones &= b;
    any_bit |= b;
  }
  return all_ones != 0xFFu && any_bit != 0;
}

}  // namespace auv::app
