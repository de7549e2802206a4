// The freshness log in two flash pages.
#include "hal/flash/flash_freshness_store.hpp"

#include <span>

#include "firmware/protocol/crc32_ieee.hpp"
#include "firmware/protocol/little_endian.hpp"

namespace auv::hal {
namespace {

constexpr std::array<std::uint8_t, 4> kMagic{'A', 'U', 'V', 'F'};
constexpr std::uint8_t kRecordMarker = 0xA5;
using Unit = std::array<std::uint8_t, kFlashProgramBytes>;
using Block = std::array<std::uint8_t, FlashFreshnessStore::kRecordBytes>;

std::uint64_t get64(const Block& b, std::size_t at) {
  return static_cast<std::uint64_t>(protocol::load_le32(b, at)) |
         static_cast<std::uint64_t>(protocol::load_le32(b, at + 4)) << 32;
}

/// The CRC field (bytes 12..15) holds the CRC-32 of bytes 0..11.
std::uint32_t crc_of(const Block& b) {
  return protocol::crc32_ieee::of(std::span<const std::uint8_t>(b.data(), 12));
}
void seal(Block& b) {
  protocol::store_le32(b, 12, crc_of(b));
}
bool sealed(const Block& b) {
  return protocol::load_le32(b, 12) == crc_of(b);
}
bool erased(const Block& b) {
  for (const std::uint8_t byte : b) {
    if (byte != 0xFF) {
      return false;
    }
  }
  return true;
}

Block read_block(const FlashPage& page, std::size_t offset) {
  Block b{};
  page.read(offset, b);
  return b;
}

/// A page's generation when its header holds, else -1 (erased or not a header: see erased()).
std::int64_t header_generation(const FlashPage& page) {
  const Block h = read_block(page, 0);
  if (!sealed(h) || h[0] != kMagic[0] || h[1] != kMagic[1] || h[2] != kMagic[2] ||
      h[3] != kMagic[3] || protocol::load_le32(h, 8) != 0) {
    return -1;
  }
  return protocol::load_le32(h, 4);
}

/// A compaction began here (the header's first unit, with the magic, is written first and
/// its CRC last): not foreign data, only a page the power cut short.
bool header_started(const FlashPage& page) {
  const Block h = read_block(page, 0);
  return h[0] == kMagic[0] && h[1] == kMagic[1] && h[2] == kMagic[2] && h[3] == kMagic[3];
}

bool page_erased(const FlashPage& page) {
  for (std::size_t at = 0; at < page.size(); at += FlashFreshnessStore::kRecordBytes) {
    if (!erased(read_block(page, at))) {
      return false;
    }
  }
  return true;
}

/// Programs a 16-byte block as its two units, the first half first.
IoStatus program_block(FlashPage& page, std::size_t offset, const Block& b) {
  Unit first{};
  Unit second{};
  for (std::size_t i = 0; i < kFlashProgramBytes; ++i) {
    first[i] = b[i];
    second[i] = b[kFlashProgramBytes + i];
  }
  if (page.program(offset, first) != IoStatus::kOk) {
    return IoStatus::kError;
  }
  return page.program(offset + kFlashProgramBytes, second);
}

}  // namespace

FlashFreshnessStore::FlashFreshnessStore(FlashPage& a, FlashPage& b) : pages_{&a, &b} {
  scan();
}

std::size_t FlashFreshnessStore::capacity() const {
  return pages_[0]->size() / kRecordBytes - 1;
}

void FlashFreshnessStore::scan() {
  const std::int64_t g0 = header_generation(*pages_[0]);
  const std::int64_t g1 = header_generation(*pages_[1]);
  if (g0 < 0 && g1 < 0) {
    // Nothing stored yet (a first boot), or something that is not ours: then never
    // written over.
    const auto unused = [](const FlashPage& page) {
      return page_erased(page) || header_started(page);
    };
    corrupt_ = !unused(*pages_[0]) || !unused(*pages_[1]);
    return;
  }
  active_ = g1 > g0 ? 1 : 0;
  generation_ = static_cast<std::uint32_t>(active_ == 1 ? g1 : g0);
  const FlashPage& page = *pages_[static_cast<std::size_t>(active_)];
  next_slot_ = capacity();
  bool ended = false;
  for (std::size_t slot = 0; slot < capacity(); ++slot) {
    const Block r = read_block(page, (slot + 1) * kRecordBytes);
    if (erased(r)) {
      if (!ended) {
        next_slot_ = slot;
        ended = true;
      }
      continue;
    }
    if (ended || torn_) {
      corrupt_ = true;  // something after the end of the log
      return;
    }
    if (!sealed(r) || r[0] != kRecordMarker || r[1] >= kMaxFreshnessSenders || r[2] != 0 ||
        r[3] != 0) {
      torn_ = true;  // a cut while it was written; only the log's last may be so
      continue;
    }
    values_[r[1]] = get64(r, 4);
    stored_[r[1]] = true;
  }
  if (torn_ && !ended) {
    next_slot_ = capacity();
  }
}

FreshnessStatus FlashFreshnessStore::load(std::size_t sender, std::uint64_t& value) {
  if (sender >= kMaxFreshnessSenders) {
    return FreshnessStatus::kBadSender;
  }
  if (corrupt_) {
    return FreshnessStatus::kCorrupt;
  }
  if (!stored_[sender]) {
    return FreshnessStatus::kMissing;
  }
  value = values_[sender];
  return FreshnessStatus::kOk;
}

FreshnessStatus FlashFreshnessStore::append(FlashPage& page, std::size_t slot, std::size_t sender,
                                            std::uint64_t value) {
  Block r{};
  r[0] = kRecordMarker;
  r[1] = static_cast<std::uint8_t>(sender);
  protocol::store_le32(r, 4, static_cast<std::uint32_t>(value));
  protocol::store_le32(r, 8, static_cast<std::uint32_t>(value >> 32));
  seal(r);
  return program_block(page, (slot + 1) * kRecordBytes, r) == IoStatus::kOk
             ? FreshnessStatus::kOk
             : FreshnessStatus::kIoError;
}

FreshnessStatus FlashFreshnessStore::compact() {
  const std::size_t target = active_ == 0 ? 1u : 0u;
  FlashPage& page = *pages_[target];
  if (page.erase() != IoStatus::kOk) {
    return FreshnessStatus::kIoError;
  }
  // The header's first unit (magic, generation) first, its CRC last: until that is
  // whole, the old page stays the active one, and this one reads as a cut-short copy.
  Block h{};
  for (std::size_t i = 0; i < kMagic.size(); ++i) {
    h[i] = kMagic[i];
  }
  protocol::store_le32(h, 4, generation_ + 1);
  seal(h);
  Unit head{};
  Unit commit{};
  for (std::size_t i = 0; i < kFlashProgramBytes; ++i) {
    head[i] = h[i];
    commit[i] = h[kFlashProgramBytes + i];
  }
  if (page.program(0, head) != IoStatus::kOk) {
    return FreshnessStatus::kIoError;
  }
  std::size_t slot = 0;
  for (std::size_t sender = 0; sender < kMaxFreshnessSenders; ++sender) {
    if (stored_[sender]) {
      if (append(page, slot++, sender, values_[sender]) != FreshnessStatus::kOk) {
        return FreshnessStatus::kIoError;
      }
    }
  }
  if (page.program(kFlashProgramBytes, commit) != IoStatus::kOk) {
    return FreshnessStatus::kIoError;
  }
  active_ = static_cast<int>(target);
  ++generation_;
  next_slot_ = slot;
  torn_ = false;
  return FreshnessStatus::kOk;
}

FreshnessStatus FlashFreshnessStore::store(std::size_t sender, std::uint64_t value) {
  if (sender >= kMaxFreshnessSenders) {
    return FreshnessStatus::kBadSender;
  }
  if (corrupt_) {
    return FreshnessStatus::kCorrupt;
  }
  const std::uint64_t before = values_[sender];
  const bool had = stored_[sender];
  if (active_ < 0 || torn_ || next_slot_ >= capacity()) {
    // A new page: the values with this one in them, then the header.
    values_[sender] = value;
    stored_[sender] = true;
    if (compact() != FreshnessStatus::kOk) {
      values_[sender] = before;
      stored_[sender] = had;
      return FreshnessStatus::kIoError;
    }
    return FreshnessStatus::kOk;
  }
  FlashPage& page = *pages_[static_cast<std::size_t>(active_)];
  const FreshnessStatus written = append(page, next_slot_, sender, value);
  ++next_slot_;  // used, whole or not
  if (written != FreshnessStatus::kOk) {
    torn_ = true;  // the next store starts a new page
    return written;
  }
  values_[sender] = value;
  stored_[sender] = true;
  return FreshnessStatus::kOk;
}

}  // namespace auv::hal
