// FreshnessStore in a file (hal/freshness_store.hpp), for auv-fw and auv-sim on Linux.
//
// The file holds every sender's value (magic "AUVF", format 1, then per sender: stored flag,
// value, value's complement; little-endian, 200 bytes). A store writes the whole table to
// PATH.tmp (mode 0600), fsyncs it, renames it over PATH and fsyncs the directory: after a
// power cut the file is the old table or the new one, never a torn mix. A file of the wrong
// size, magic or format, or whose value and complement disagree, is kCorrupt. No heap (the
// firmware rules): the path lives in the object, at most kMaxPathBytes - 5 characters.
#pragma once

#include <array>

#include "hal/freshness_store.hpp"
#include "hal/linux/file_replacer.hpp"

namespace auv::hal {

class FileFreshnessStore final : public FreshnessStore {
 public:
  /// A path too long (or empty) leaves the store unusable: every call is then kIoError.
  explicit FileFreshnessStore(const char* path);
  [[nodiscard]] bool usable() const { return file_.usable(); }

  FreshnessStatus load(std::size_t sender, std::uint64_t& value) override;
  FreshnessStatus store(std::size_t sender, std::uint64_t value) override;

  static constexpr std::size_t kFileBytes = 8 + kMaxFreshnessSenders * 24;
  static constexpr std::size_t kMaxPathBytes = FileReplacer::kMaxPathBytes;

 private:
  /// Reads the file into the table once; kMissing (an empty table) when there is none.
  FreshnessStatus read_once();

  FileReplacer file_;
  std::array<std::uint64_t, kMaxFreshnessSenders> values_{};
  std::array<bool, kMaxFreshnessSenders> stored_{};
  FreshnessStatus file_status_ = FreshnessStatus::kOk;
  bool read_ = false;
};

}  // namespace auv::hal
