// The rotated bus key in two NOR flash pages (hal/flash/flash_key_store.hpp) on RAM pages
// with NOR's rules: nothing stored on erased pages, a key and its id across a "reboot", the
// two pages taken in turn, a power cut at every flash operation of a run of rotations (the
// old key or the new one after it, never a mix, never none once one was stored), and pages
// that are not ours or whose record is torn read as no key.
#include <array>
#include <cstdint>

#include "hal/flash/flash_key_store.hpp"
#include "hal/loopback/ram_flash_page.hpp"

// After the standard headers: CppUTest's leak checks redefine new.
#include <CppUTest/TestHarness.h>

using auv::hal::FlashKeyStore;
using auv::hal::KeyStoreStatus;

namespace {

using Page = auv::hal::RamFlashPage<64>;
using Key = std::array<std::uint8_t, auv::hal::kBusKeyBytes>;

/// The key of rotation n: every byte tells it apart from the others.
Key key_of(unsigned n) {
  Key k{};
  for (std::size_t i = 0; i < k.size(); ++i) {
    k[i] = static_cast<std::uint8_t>(n * 37u + i * 11u + 1u);
  }
  return k;
}

/// A page whose n-th program call fails: after writing the unit (`writes`: a flash that
/// reports an error it did not have) or without writing it.
struct FaultyPage final : auv::hal::FlashPage {
  Page inner;
  int fail_on = -1;
  bool writes = false;
  int programs = 0;
  [[nodiscard]] std::size_t size() const override { return inner.size(); }
  void read(std::size_t offset, std::span<std::uint8_t> out) const override {
    inner.read(offset, out);
  }
  auv::hal::IoStatus erase() override { return inner.erase(); }
  auv::hal::IoStatus program(
      std::size_t offset,
      std::span<const std::uint8_t, auv::hal::kFlashProgramBytes> unit) override {
    if (programs++ != fail_on) {
      return inner.program(offset, unit);
    }
    if (writes) {
      (void)inner.program(offset, unit);
    }
    return auv::hal::IoStatus::kError;
  }
};

}  // namespace

TEST_GROUP(FlashKeyStore) {
  Page a;
  Page b;
};

TEST(FlashKeyStore, ErasedPagesHoldNoKeyAndARotatedKeyOutlivesAReboot) {
  Key key{};
  std::uint8_t id = 0;
  CHECK_FALSE(FlashKeyStore(a, b).load(key, id));
  for (unsigned n = 1; n <= 300; ++n) {  // past 255: the ids wrap
    FlashKeyStore store(a, b);
    CHECK(store.store(key_of(n), static_cast<std::uint8_t>(n)) == KeyStoreStatus::kOk);
    FlashKeyStore rebooted(a, b);
    CHECK_TRUE(rebooted.load(key, id));
    LONGS_EQUAL(n % 256, id);
    CHECK(key == key_of(n));
  }
}

TEST(FlashKeyStore, APowerCutAtAnyFlashOperationLeavesTheOldKeyOrTheNew) {
  // Three rotations, cut at their n-th flash operation for every n (each is an erase and
  // four units): after the reboot the key is the last whose store said kOk or the one being
  // stored, whole, and the next rotation goes through.
  for (std::uint32_t cut = 0; cut < 16; ++cut) {
    auv::hal::FlashPowerCut power;
    Page pa(&power);
    Page pb(&power);
    unsigned ok = 0;
    unsigned trying = 0;
    {
      FlashKeyStore store(pa, pb);
      power.cut_after(cut);
      for (unsigned n = 1; n <= 3; ++n) {
        trying = n;
        if (store.store(key_of(n), static_cast<std::uint8_t>(n)) != KeyStoreStatus::kOk) {
          break;
        }
        ok = n;
      }
    }
    power.restore();
    FlashKeyStore rebooted(pa, pb);
    Key key{};
    std::uint8_t id = 0;
    const bool found = rebooted.load(key, id);
    if (ok == 0) {
      CHECK(!found || (id == trying && key == key_of(trying)));
    } else {
      CHECK_TRUE(found);
      CHECK((id == ok && key == key_of(ok)) || (id == trying && key == key_of(trying)));
    }
    CHECK(rebooted.store(key_of(9), 9) == KeyStoreStatus::kOk);
    CHECK_TRUE(FlashKeyStore(pa, pb).load(key, id));
    LONGS_EQUAL(9, id);
  }
}

TEST(FlashKeyStore, ATornOrForeignRecordIsNoKeyAndAFailingPageIsReported) {
  FlashKeyStore store(a, b);
  CHECK(store.store(key_of(1), 1) == KeyStoreStatus::kOk);
  CHECK(store.store(key_of(2), 2) == KeyStoreStatus::kOk);
  // One bit of the newest record's key changed (a torn or worn write): its CRC fails, and
  // the other page's key 1 is the one found.
  const std::array<std::uint8_t, 8> zero{};
  Page* newest = nullptr;
  for (Page* p : {&a, &b}) {
    std::array<std::uint8_t, 8> id_unit{};
    p->read(0, id_unit);
    if (id_unit[4] == 2) {
      newest = p;
    }
  }
  CHECK(newest != nullptr);
  std::array<std::uint8_t, 32> record{};
  newest->read(0, record);
  CHECK(newest->erase() == auv::hal::IoStatus::kOk);
  record[9] ^= 0x01;  // the key's second byte, rewritten with one bit changed
  for (std::size_t u = 0; u < 4; ++u) {
    CHECK(newest->program(u * 8, std::span<const std::uint8_t, 8>(record.data() + u * 8, 8)) ==
          auv::hal::IoStatus::kOk);
  }
  Key key{};
  std::uint8_t id = 0;
  CHECK_TRUE(FlashKeyStore(a, b).load(key, id));
  LONGS_EQUAL(1, id);
  CHECK(key == key_of(1));
  // Pages of something else: no key.
  Page c;
  Page d;
  CHECK(c.program(0, zero) == auv::hal::IoStatus::kOk);
  CHECK_FALSE(FlashKeyStore(c, d).load(key, id));
  // A page whose units cannot be programmed: the store says so.
  auv::hal::FlashPowerCut dead;
  Page e(&dead);
  Page f(&dead);
  dead.cut_after(0);
  CHECK(FlashKeyStore(e, f).store(key_of(3), 3) == KeyStoreStatus::kIoError);
}

TEST(FlashKeyStore, AStoreSaysStoredExactlyWhenARebootTakesTheNewKey) {
  // The review's case: the third rotation's CRC unit fails. Whether the flash wrote it or
  // not, the answer must be what a reboot takes, and a retry must go through.
  for (const bool writes : {true, false}) {
    FaultyPage fa;
    FaultyPage fb;
    FlashKeyStore store(fa, fb);
    CHECK(store.store(key_of(1), 1) == KeyStoreStatus::kOk);  // page a
    CHECK(store.store(key_of(2), 2) == KeyStoreStatus::kOk);  // page b
    fa.fail_on = fa.programs + 3;                             // the next record's CRC unit
    fa.writes = writes;
    const KeyStoreStatus third = store.store(key_of(3), 3);
    Key key{};
    std::uint8_t id = 0;
    CHECK_TRUE(FlashKeyStore(fa, fb).load(key, id));
    if (third == KeyStoreStatus::kOk) {
      CHECK_TRUE(writes);  // only a unit that is on the flash makes it stored
      LONGS_EQUAL(3, id);
      CHECK(key == key_of(3));
    } else {
      CHECK_FALSE(writes);
      LONGS_EQUAL(2, id);  // the old key, whole
      CHECK(key == key_of(2));
      // The retry with another key under the same id goes through and is what boots.
      CHECK(store.store(key_of(33), 3) == KeyStoreStatus::kOk);
      CHECK_TRUE(FlashKeyStore(fa, fb).load(key, id));
      LONGS_EQUAL(3, id);
      CHECK(key == key_of(33));
    }
  }
}
