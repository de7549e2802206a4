// The freshness store in two NOR flash pages (hal/flash/flash_freshness_store.hpp) on RAM
// pages with NOR's rules (hal/loopback/ram_flash_page.hpp): values per sender across a
// "reboot" (a new store over the same pages), the log's compaction into the other page, a
// power cut at every single flash operation of a run of stores (the old value or the new one
// after it, never another, never missing once stored), and corruption refused.
#include <array>
#include <cstdint>
#include <vector>

#include "hal/baremetal/memory_flash_page.hpp"
#include "hal/flash/flash_freshness_store.hpp"
#include "hal/loopback/ram_flash_page.hpp"

// After the standard headers: CppUTest's leak checks redefine new.
#include <CppUTest/TestHarness.h>

using auv::hal::FlashFreshnessStore;
using auv::hal::FreshnessStatus;

namespace {

using Page = auv::hal::RamFlashPage<256>;  // 15 records a page: compaction comes soon

std::uint64_t loaded(FlashFreshnessStore& store, std::size_t sender) {
  std::uint64_t v = 0;
  CHECK(store.load(sender, v) == FreshnessStatus::kOk);
  return v;
}

}  // namespace

TEST_GROUP(FlashFreshnessStore) {
  Page a;
  Page b;
};

TEST(FlashFreshnessStore, ErasedPagesHoldNothingAndAValueOutlivesAReboot) {
  {
    FlashFreshnessStore store(a, b);
    std::uint64_t v = 0;
    CHECK(store.load(0, v) == FreshnessStatus::kMissing);
    CHECK(store.store(0, 4097) == FreshnessStatus::kOk);
    CHECK(store.store(2, 77) == FreshnessStatus::kOk);
    CHECK(store.store(0, 8193) == FreshnessStatus::kOk);
    CHECK(store.load(8, v) == FreshnessStatus::kBadSender);
  }
  FlashFreshnessStore rebooted(a, b);
  LONGS_EQUAL(8193, loaded(rebooted, 0));
  LONGS_EQUAL(77, loaded(rebooted, 2));
  std::uint64_t v = 0;
  CHECK(rebooted.load(1, v) == FreshnessStatus::kMissing);
  CHECK(rebooted.store(1, 5) == FreshnessStatus::kOk);
  LONGS_EQUAL(5, loaded(rebooted, 1));
}

TEST(FlashFreshnessStore, AFullPageIsCompactedIntoTheOtherAndEraseCountsStayLow) {
  FlashFreshnessStore store(a, b);
  const std::size_t capacity = store.capacity();
  LONGS_EQUAL(15, capacity);
  for (std::uint64_t k = 1; k <= 1000; ++k) {
    CHECK(store.store(k % 3, k * 4096) == FreshnessStatus::kOk);
  }
  FlashFreshnessStore rebooted(a, b);
  LONGS_EQUAL(999 * 4096, loaded(rebooted, 0));
  LONGS_EQUAL(1000 * 4096, loaded(rebooted, 1));
  LONGS_EQUAL(998 * 4096, loaded(rebooted, 2));
  // Each compaction erases one page and copies the three values: 1000 stores in pages of
  // 15 records are about 1000 / 12 compactions, one erase each.
  const std::uint32_t erases = a.erases() + b.erases();
  CHECK(erases >= 1000 / 13 && erases <= 1000 / 11 + 2);
}

TEST(FlashFreshnessStore, APowerCutAtAnyFlashOperationLeavesTheOldValueOrTheNew) {
  // A run of stores, cut at its n-th flash operation for every n: after the reboot each
  // sender's value is one that was stored (the last whose store said kOk, or the one being
  // stored when the power went), and the store goes on.
  for (std::uint32_t cut = 0; cut < 120; ++cut) {
    auv::hal::FlashPowerCut power;
    Page pa(&power);
    Page pb(&power);
    std::vector<std::uint64_t> ok(3, 0);  // the last value whose store said kOk
    std::vector<std::uint64_t> trying(3, 0);
    {
      FlashFreshnessStore store(pa, pb);
      power.cut_after(cut);
      for (std::uint64_t k = 1; k <= 40; ++k) {
        const std::size_t sender = k % 3;
        trying[sender] = k;
        if (store.store(sender, k) != FreshnessStatus::kOk) {
          break;
        }
        ok[sender] = k;
      }
    }
    power.restore();
    FlashFreshnessStore rebooted(pa, pb);
    CHECK_FALSE(rebooted.corrupt());
    for (std::size_t s = 0; s < 3; ++s) {
      std::uint64_t v = 0;
      const FreshnessStatus status = rebooted.load(s, v);
      if (ok[s] == 0) {
        CHECK(status == FreshnessStatus::kMissing ||
              (status == FreshnessStatus::kOk && v == trying[s]));
      } else {
        CHECK(status == FreshnessStatus::kOk);
        CHECK(v == ok[s] || v == trying[s]);
      }
    }
    CHECK(rebooted.store(0, 1000) == FreshnessStatus::kOk);
    FlashFreshnessStore again(pa, pb);
    LONGS_EQUAL(1000, loaded(again, 0));
  }
}

TEST(FlashFreshnessStore, ACorruptRecordOrAForeignPageIsRefusedAndNeverWrittenOver) {
  {
    FlashFreshnessStore store(a, b);
    for (std::uint64_t k = 1; k <= 5; ++k) {
      CHECK(store.store(0, k) == FreshnessStatus::kOk);
    }
  }
  a.flip(16 * 2 + 5, 0x10);  // a bit of the second record's value, records after it
  FlashFreshnessStore flipped(a, b);
  CHECK_TRUE(flipped.corrupt());
  std::uint64_t v = 0;
  CHECK(flipped.load(0, v) == FreshnessStatus::kCorrupt);
  CHECK(flipped.store(0, 6) == FreshnessStatus::kCorrupt);
  const std::uint32_t programs = a.programs() + b.programs();
  (void)flipped.store(1, 6);
  LONGS_EQUAL(programs, a.programs() + b.programs());
  // Pages with something that is not a log in them.
  Page foreign_a;
  Page foreign_b;
  foreign_a.flip(100, 0x01);
  FlashFreshnessStore foreign(foreign_a, foreign_b);
  CHECK(foreign.load(0, v) == FreshnessStatus::kCorrupt);
  CHECK(foreign.store(0, 1) == FreshnessStatus::kCorrupt);
}

TEST(FlashFreshnessStore, TheBareMetalPageKeepsNorsRulesAndCarriesTheStore) {
  // hal/baremetal/memory_flash_page.hpp over a buffer, as the flight image's .auv_freshness
  // section (erased in the image as built).
  std::array<std::uint8_t, 2 * 256> region{};
  region.fill(0xFF);
  auv::hal::MemoryFlashPage pa(region.data(), 256);
  auv::hal::MemoryFlashPage pb(region.data() + 256, 256);
  const std::array<std::uint8_t, 8> unit{1, 2, 3, 4, 5, 6, 7, 8};
  CHECK(pa.program(16, unit) == auv::hal::IoStatus::kOk);
  CHECK(pa.program(16, unit) == auv::hal::IoStatus::kError);   // not erased since
  CHECK(pa.program(20, unit) == auv::hal::IoStatus::kError);   // misaligned
  CHECK(pa.program(256, unit) == auv::hal::IoStatus::kError);  // beyond the page
  CHECK(pa.erase() == auv::hal::IoStatus::kOk);
  LONGS_EQUAL(0xFF, region[16]);
  {
    FlashFreshnessStore store(pa, pb);
    for (std::uint64_t k = 1; k <= 100; ++k) {
      CHECK(store.store(k % 4, k) == FreshnessStatus::kOk);
    }
  }
  FlashFreshnessStore rebooted(pa, pb);
  LONGS_EQUAL(100, loaded(rebooted, 0));
  LONGS_EQUAL(97, loaded(rebooted, 1));
  LONGS_EQUAL(99, loaded(rebooted, 3));
  // Zeroed memory (a section the image left out) is no log: refused, not read as values.
  std::array<std::uint8_t, 2 * 256> zeroed{};
  auv::hal::MemoryFlashPage za(zeroed.data(), 256);
  auv::hal::MemoryFlashPage zb(zeroed.data() + 256, 256);
  FlashFreshnessStore from_zeros(za, zb);
  CHECK_TRUE(from_zeros.corrupt());
}
