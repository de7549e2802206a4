// KeyStore in two pages of NOR flash (hal/flash_page.hpp): where a bare-metal node keeps a
// rotated bus key (hal/key_store.hpp), safe against a power cut at any moment.
//
// Each page holds at most one record of 32 bytes, programmed in four units: magic "AUVK",
// the key id, 3 zero bytes; the key (16 bytes); the CRC-32 of bytes 0..23 and 4 zero bytes
// (little-endian), the CRC's unit last. A store erases the page that does not hold the
// newest record and writes the new one there, so a cut leaves the old key whole; the newest
// of two whole records is the one whose id is ahead (modulo 256, by less than 128). With no
// whole record the node runs on its provisioned key (id 0, firmware/app/baremetal/bus_key.hpp).
// A store says kOk exactly when a reboot would take the new key (read back), whatever the
// flash calls reported; otherwise it erases the page it wrote, so kIoError leaves the old key
// the one a reboot takes. Wear: one erase per rotation (two when a store fails).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "hal/flash_page.hpp"
#include "hal/key_store.hpp"

namespace auv::hal {

class FlashKeyStore final : public KeyStore {
 public:
  static constexpr std::size_t kRecordBytes = 32;

  /// Contract: both pages at least kRecordBytes, outliving the store.
  FlashKeyStore(FlashPage& a, FlashPage& b);

  /// The newest whole record: true, with its key and id; false when none is stored.
  [[nodiscard]] bool load(std::array<std::uint8_t, kBusKeyBytes>& key, std::uint8_t& id) const;

  KeyStoreStatus store(std::span<const std::uint8_t, kBusKeyBytes> key, std::uint8_t id) override;

 private:
  /// The page holding the newest whole record (0 or 1), or -1 when neither does.
  [[nodiscard]] int newest() const;
  [[nodiscard]] bool read_record(std::size_t page,
                                 std::array<std::uint8_t, kRecordBytes>& out) const;
  /// A reboot would take `key` as key `id`.
  [[nodiscard]] bool boots_with(std::span<const std::uint8_t, kBusKeyBytes> key,
                                std::uint8_t id) const;

  std::array<FlashPage*, 2> pages_;
};

}  // namespace auv::hal
