// FreshnessStore in two pages of NOR flash (hal/flash_page.hpp): the bare-metal back end of
// hal/freshness_store.hpp, written sparingly and safe against a power cut at any moment.
//
// Each page: a 16-byte header (magic "AUVF", generation u32, 4 zero bytes, CRC-32 of bytes
// 0..11), then a log of 16-byte records (0xA5, sender, 2 zero bytes, value u64, CRC-32 of
// bytes 0..11; all little-endian), each programmed in two units. The page whose header holds
// with the higher generation is the active one; in it the last record of a sender is its
// value. A store appends a record; when the page is full (or its last record was torn by a
// power cut), the latest value of every sender goes to the other page, erased first, and that
// page's header, whose CRC is written last, makes it the active one. So a cut leaves the old
// value or the new one, never anything else; store() says kOk only once the new one is whole.
//
// What it refuses, never reading a wrong value as a right one: a record that fails its CRC
// before the end of the log, or pages that are neither erased nor one of ours (the magic),
// are kCorrupt (the stream stops, docs/security.md), and such pages are never written over.
//
// Wear: a 4 KiB page holds 255 records; the freshness policy writes a stream's value once
// per 4,096 groups, about 211 times a day at 10 Hz (firmware/protocol/freshness.hpp), so the
// node's two 10 Hz slots fill a page in 0.6 days and each page is erased every 1.2 days:
// some 3,000 erases in ten years, against the 10,000 that NOR flash is rated for.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "hal/flash_page.hpp"
#include "hal/freshness_store.hpp"

namespace auv::hal {

class FlashFreshnessStore final : public FreshnessStore {
 public:
  inline static constexpr std::size_t kRecordBytes = 16;

  /// Reads the pages (contract: both the same size, a multiple of 16, at least 64 bytes, and
  /// outliving the store).
  FlashFreshnessStore(FlashPage& a, FlashPage& b);

  FreshnessStatus load(std::size_t sender, std::uint64_t& value) override;
  FreshnessStatus store(std::size_t sender, std::uint64_t value) override;

  /// Records a page holds after its header.
  [[nodiscard]] std::size_t capacity() const;
  /// Whether the pages held a corrupt log when read (every load and store refuses then).
  [[nodiscard]] bool corrupt() const { return corrupt_; }

 private:
  /// Reads both pages: the active one, its records, where the log ends.
  void scan();
  /// Writes `values` (and the senders that have one) to the other page and makes it active.
  FreshnessStatus compact();
  FreshnessStatus append(FlashPage& page, std::size_t slot, std::size_t sender,
                         std::uint64_t value);

  std::array<FlashPage*, 2> pages_;
  int active_ = -1;  ///< -1: neither page has a header (both erased: nothing stored)
  std::uint32_t generation_ = 0;
  std::size_t next_slot_ = 0;  ///< the first free record slot of the active page
  bool torn_ = false;          ///< the active page's last record is incomplete
  bool corrupt_ = false;
  std::array<std::uint64_t, kMaxFreshnessSenders> values_{};
  std::array<bool, kMaxFreshnessSenders> stored_{};
};

}  // namespace auv::hal
