// A flash page in the memory map, written with stores (the QEMU stand-in).
#include "hal/baremetal/memory_flash_page.hpp"

namespace auv::hal {

void MemoryFlashPage::read(std::size_t offset, std::span<std::uint8_t> out) const {
  for (std::size_t i = 0; i < out.size() && offset + i < bytes_; ++i) {
    out[i] = base_[offset + i];
  }
}

IoStatus MemoryFlashPage::erase() {
  for (std::size_t i = 0; i < bytes_; ++i) {
    base_[i] = 0xFF;
  }
  return IoStatus::kOk;
}

IoStatus MemoryFlashPage::program(std::size_t offset,
                                  std::span<const std::uint8_t, kFlashProgramBytes> unit) {
  if (offset % kFlashProgramBytes != 0 || offset + kFlashProgramBytes > bytes_) {
    return IoStatus::kError;
  }
  for (std::size_t i = 0; i < kFlashProgramBytes; ++i) {
    if (base_[offset + i] != 0xFF) {
      return IoStatus::kError;  // programmed since its erase: NOR would not take it
    }
  }
  for (std::size_t i = 0; i < kFlashProgramBytes; ++i) {
    base_[offset + i] = unit[i];
  }
  return IoStatus::kOk;
}

}  // namespace auv::hal
