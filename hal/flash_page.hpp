// One erasable page of NOR flash, as a freshness store keeps its log in it
// (hal/flash/flash_freshness_store.hpp). What every NOR flash does: an erase sets every byte
// to 0xFF; programming only clears bits, in aligned units of kFlashProgramBytes, each unit
// once between erases. Back ends: hal/loopback/ram_flash_page.hpp (RAM with NOR's rules, for
// tests and the QEMU images, which have no flash controller); an MCU's port drives its flash
// controller behind the same three calls.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include "hal/io_status.hpp"

namespace auv::hal {

/// The programming unit (a double word: STM32L4/G4/H7-class flash; byte-programmable parts
/// take it as eight bytes).
inline constexpr std::size_t kFlashProgramBytes = 8;

class FlashPage {
 public:
  [[nodiscard]] virtual std::size_t size() const = 0;
  /// Copies out.size() bytes from offset. Contract: offset + out.size() <= size().
  virtual void read(std::size_t offset, std::span<std::uint8_t> out) const = 0;
  /// Every byte to 0xFF. kOk once done.
  virtual IoStatus erase() = 0;
  /// Programs one unit at an offset that is a multiple of kFlashProgramBytes. kError when it
  /// is out of the page, misaligned, or was programmed since the last erase.
  virtual IoStatus program(std::size_t offset,
                           std::span<const std::uint8_t, kFlashProgramBytes> unit) = 0;

 protected:
  FlashPage() = default;
  FlashPage(const FlashPage&) = default;
  FlashPage& operator=(const FlashPage&) = default;
  ~FlashPage() = default;
};

}  // namespace auv::hal
