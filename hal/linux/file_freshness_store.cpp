// FreshnessStore in a file.
#include "hal/linux/file_freshness_store.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "hal/linux/read_up_to.hpp"

namespace auv::hal {

namespace {

constexpr std::uint32_t kMagic = 0x46565541u;  // "AUVF" little-endian
constexpr std::uint32_t kFormat = 1;

void put(std::uint8_t* out, std::uint64_t v, int bytes) {
  for (int i = 0; i < bytes; ++i) {
    out[i] = static_cast<std::uint8_t>(v >> (8 * i));
  }
}

std::uint64_t get(const std::uint8_t* in, int bytes) {
  std::uint64_t v = 0;
  for (int i = 0; i < bytes; ++i) {
    v |= static_cast<std::uint64_t>(in[i]) << (8 * i);
  }
  return v;
}

}  // namespace

FileFreshnessStore::FileFreshnessStore(const char* path) : file_(path) {}

FreshnessStatus FileFreshnessStore::read_once() {
  if (!file_.usable()) {
    return FreshnessStatus::kIoError;
  }
  if (read_) {
    return file_status_;
  }
  read_ = true;
  const int fd = ::open(file_.path(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    file_status_ = errno == ENOENT ? FreshnessStatus::kMissing : FreshnessStatus::kIoError;
    return file_status_;
  }
  std::array<std::uint8_t, kFileBytes + 1> buffer{};  // one more: a longer file is corrupt
  const long read = read_up_to(fd, buffer.data(), buffer.size());
  if (read < 0) {
    ::close(fd);
    file_status_ = FreshnessStatus::kIoError;
    return file_status_;
  }
  const auto size = static_cast<std::size_t>(read);
  ::close(fd);
  if (size != kFileBytes || get(&buffer[0], 4) != kMagic || get(&buffer[4], 4) != kFormat) {
    file_status_ = FreshnessStatus::kCorrupt;
    return file_status_;
  }
  for (std::size_t s = 0; s < kMaxFreshnessSenders; ++s) {
    const std::uint8_t* entry = &buffer[8 + 24 * s];
    const std::uint64_t flag = get(entry, 8);
    const std::uint64_t value = get(entry + 8, 8);
    const std::uint64_t complement = get(entry + 16, 8);
    if (flag > 1 || value != ~complement) {
      file_status_ = FreshnessStatus::kCorrupt;
      return file_status_;
    }
    stored_[s] = flag == 1;
    values_[s] = value;
  }
  file_status_ = FreshnessStatus::kOk;
  return file_status_;
}

FreshnessStatus FileFreshnessStore::load(std::size_t sender, std::uint64_t& value) {
  if (sender >= kMaxFreshnessSenders) {
    return FreshnessStatus::kBadSender;
  }
  const FreshnessStatus file = read_once();
  if (file != FreshnessStatus::kOk) {
    return file;
  }
  if (!stored_[sender]) {
    return FreshnessStatus::kMissing;
  }
  value = values_[sender];
  return FreshnessStatus::kOk;
}

FreshnessStatus FileFreshnessStore::store(std::size_t sender, std::uint64_t value) {
  if (sender >= kMaxFreshnessSenders) {
    return FreshnessStatus::kBadSender;
  }
  const FreshnessStatus file = read_once();
  if (file == FreshnessStatus::kCorrupt || file == FreshnessStatus::kIoError) {
    return file;  // never overwrite what could not be read: the operator must look
  }
  std::array<std::uint64_t, kMaxFreshnessSenders> values = values_;
  std::array<bool, kMaxFreshnessSenders> stored = stored_;
  values[sender] = value;
  stored[sender] = true;

  std::array<std::uint8_t, kFileBytes> buffer{};
  put(&buffer[0], kMagic, 4);
  put(&buffer[4], kFormat, 4);
  for (std::size_t s = 0; s < kMaxFreshnessSenders; ++s) {
    put(&buffer[8 + 24 * s], stored[s] ? 1 : 0, 8);
    put(&buffer[8 + 24 * s + 8], values[s], 8);
    put(&buffer[8 + 24 * s + 16], ~values[s], 8);
  }
  const FileReplacer::Result replaced = file_.replace(buffer.data(), buffer.size());
  if (replaced == FileReplacer::Result::kFailed) {
    return FreshnessStatus::kIoError;
  }
  values_ = values;  // the file holds them now
  stored_ = stored;
  file_status_ = FreshnessStatus::kOk;
  return replaced == FileReplacer::Result::kDurable ? FreshnessStatus::kOk
                                                    : FreshnessStatus::kIoError;
}

}  // namespace auv::hal
