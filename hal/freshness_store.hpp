// Where the bus authentication keeps its freshness values across a reboot (issue 13 part 2:
// "freshness survives a reboot of either side"): one 64-bit value per sender. A receiver
// that forgot the last value it accepted would accept a recording of older frames; a sender
// that forgot its own would repeat values a receiver has seen. What is stored, and how
// sparingly (a value ahead of the one in use, so that most ticks write nothing), is the
// protocol's choice; this is only the storage.
//
// Back ends: hal/linux (a file, replaced atomically), hal/loopback (RAM: tests and the QEMU
// images); on bare metal a reserved flash page.
#pragma once

#include <cstddef>
#include <cstdint>

namespace auv::hal {

inline constexpr std::size_t kMaxFreshnessSenders = 8;

enum class [[nodiscard]] FreshnessStatus : std::uint8_t{
    kOk = 0,
    kMissing,    ///< nothing stored yet (a first boot): the caller decides, never "0 is fine"
    kCorrupt,    ///< something is stored but fails its check (size, magic, CRC)
    kIoError,    ///< the storage could not be read or written
    kBadSender,  ///< sender >= kMaxFreshnessSenders
};

class FreshnessStore {
 public:
  /// The value last stored for `sender`.
  virtual FreshnessStatus load(std::size_t sender, std::uint64_t& value) = 0;
  /// Stores `value` for `sender`; kOk only once it would survive a power cut.
  virtual FreshnessStatus store(std::size_t sender, std::uint64_t value) = 0;

 protected:
  FreshnessStore() = default;
  FreshnessStore(const FreshnessStore&) = default;
  FreshnessStore& operator=(const FreshnessStore&) = default;
  ~FreshnessStore() = default;
};

}  // namespace auv::hal
