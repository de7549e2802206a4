// A FlashPage over a region of the memory map (hal/flash_page.hpp) that is written with plain
// stores: the stand-in for the QEMU MPS2 images, whose "flash" is RAM, keeping NOR's rules in
// software (a unit is programmed only where it reads erased, and only clears bits; an erase
// sets 0xFF). A vehicle's port programs and erases through its MCU's flash controller instead
// (STM32: unlock, PG / PER, BSY) behind the same three calls; the store above is the same.
#pragma once

#include <cstddef>
#include <cstdint>

#include "hal/flash_page.hpp"

namespace auv::hal {

class MemoryFlashPage final : public FlashPage {
 public:
  /// Contract: [base, base + bytes) is a page of its own, bytes a multiple of
  /// kFlashProgramBytes, for the page's lifetime.
  MemoryFlashPage(std::uint8_t* base, std::size_t bytes) : base_(base), bytes_(bytes) {}

  [[nodiscard]] std::size_t size() const override { return bytes_; }
  void read(std::size_t offset, std::span<std::uint8_t> out) const override;
  IoStatus erase() override;
  IoStatus program(std::size_t offset,
                   std::span<const std::uint8_t, kFlashProgramBytes> unit) override;

 private:
  std::uint8_t* base_;
  std::size_t bytes_;
};

}  // namespace auv::hal
