// A rotated bus key in two flash pages.
#include "hal/flash/flash_key_store.hpp"

#include <span>

#include "firmware/protocol/crc32_ieee.hpp"
#include "firmware/protocol/little_endian.hpp"

namespace auv::hal {
namespace {

constexpr std::array<std::uint8_t, 4> kMagic{'A', 'U', 'V', 'K'};
constexpr std::size_t kIdAt = 4;
constexpr std::size_t kKeyAt = 8;
constexpr std::size_t kCrcAt = 24;
using Record = std::array<std::uint8_t, FlashKeyStore::kRecordBytes>;

std::uint32_t crc_of(const Record& r) {
  return protocol::crc32_ieee::of(std::span<const std::uint8_t>(r.data(), kCrcAt));
}

void wipe(Record& r) {
  volatile std::uint8_t* p = r.data();
  for (std::size_t i = 0; i < r.size(); ++i) {
    p[i] = 0;
  }
}

}  // namespace

FlashKeyStore::FlashKeyStore(FlashPage& a, FlashPage& b) : pages_{&a, &b} {}

bool FlashKeyStore::read_record(std::size_t page, Record& out) const {
  pages_[page]->read(0, out);
  for (std::size_t i = 0; i < kMagic.size(); ++i) {
    if (out[i] != kMagic[i]) {
      return false;
    }
  }
  return protocol::load_le32(out, kCrcAt) == crc_of(out);
}

int FlashKeyStore::newest() const {
  Record a{};
  Record b{};
  const bool has_a = read_record(0, a);
  const bool has_b = read_record(1, b);
  int page = -1;
  if (has_a && has_b) {
    // Serial-number order: b is newer when its id is ahead of a's by 1..127.
    const auto ahead = static_cast<std::uint8_t>(b[kIdAt] - a[kIdAt]);
    page = ahead != 0 && ahead < 128 ? 1 : 0;
  } else if (has_a || has_b) {
    page = has_a ? 0 : 1;
  }
  wipe(a);
  wipe(b);
  return page;
}

bool FlashKeyStore::load(std::array<std::uint8_t, kBusKeyBytes>& key, std::uint8_t& id) const {
  const int page = newest();
  if (page < 0) {
    return false;
  }
  Record r{};
  (void)read_record(static_cast<std::size_t>(page), r);
  for (std::size_t i = 0; i < key.size(); ++i) {
    key[i] = r[kKeyAt + i];
  }
  id = r[kIdAt];
  wipe(r);
  return true;
}

KeyStoreStatus FlashKeyStore::store(std::span<const std::uint8_t, kBusKeyBytes> key,
                                    std::uint8_t id) {
  // The page without the newest record: the newest stays whole whatever happens here.
  const std::size_t target = newest() == 0 ? 1 : 0;
  FlashPage& page = *pages_[target];
  Record r{};
  for (std::size_t i = 0; i < kMagic.size(); ++i) {
    r[i] = kMagic[i];
  }
  r[kIdAt] = id;
  for (std::size_t i = 0; i < key.size(); ++i) {
    r[kKeyAt + i] = key[i];
  }
  protocol::store_le32(r, kCrcAt, crc_of(r));
  // What the flash says counts, not what the calls said: a unit that was written but
  // reported failed still makes the record the one a reboot takes.
  (void)page.erase();
  for (std::size_t unit = 0; unit < kRecordBytes / kFlashProgramBytes; ++unit) {
    const std::size_t at = unit * kFlashProgramBytes;
    if (page.program(at, std::span<const std::uint8_t, kFlashProgramBytes>(
                             r.data() + at, kFlashProgramBytes)) != IoStatus::kOk) {
      break;
    }
  }
  wipe(r);
  if (boots_with(key, id)) {
    return KeyStoreStatus::kOk;
  }
  // Not the key a reboot takes: make sure no part of it ever is (kIoError must mean "the old
  // key survives"), erasing the page again. A record of the same id whole on both pages (an
  // erase that failed too) would leave a reboot's choice to the tie: said, not hidden.
  (void)page.erase();
  return KeyStoreStatus::kIoError;
}

bool FlashKeyStore::boots_with(std::span<const std::uint8_t, kBusKeyBytes> key,
                               std::uint8_t id) const {
  std::array<std::uint8_t, kBusKeyBytes> check{};
  std::uint8_t check_id = 0;
  bool same = load(check, check_id) && check_id == id;
  for (std::size_t i = 0; i < key.size(); ++i) {
    same = same && check[i] == key[i];
  }
  volatile std::uint8_t* p = check.data();
  for (std::size_t i = 0; i < check.size(); ++i) {
    p[i] = 0;
  }
  return same;
}

}  // namespace auv::hal
