// A FlashPage in RAM that keeps NOR flash's rules (hal/flash_page.hpp): erased bytes are
// 0xFF, a unit is programmed once between erases and only clears bits. For tests and the
// QEMU images. A test can cut the power (FlashPowerCut, shared by a device's pages): the
// operation the cut hits is left half done (a unit's first half programmed, or half the page
// erased), as a real cut would leave it, and nothing goes after it.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "hal/flash_page.hpp"

namespace auv::hal {

/// A power supply that goes off after a given number of flash operations, shared by the
/// pages of one device: the operation it hits is left half done and fails, and every one
/// after it fails, until restore().
class FlashPowerCut {
 public:
  void cut_after(std::uint32_t operations) {
    armed_ = true;
    left_ = operations;
  }
  void restore() {
    armed_ = false;
    dead_ = false;
  }
  /// For the page: false when the power is off; hit: this operation is the one cut short.
  [[nodiscard]] bool operate(bool& hit) {
    hit = false;
    if (dead_) {
      return false;
    }
    if (armed_) {
      if (left_ == 0) {
        hit = true;
        dead_ = true;
        armed_ = false;
      } else {
        --left_;
      }
    }
    return true;
  }

 private:
  bool armed_ = false;
  bool dead_ = false;
  std::uint32_t left_ = 0;
};

template <std::size_t kBytes>
class RamFlashPage final : public FlashPage {
  static_assert(kBytes % kFlashProgramBytes == 0 && kBytes >= 2 * kFlashProgramBytes);

 public:
  explicit RamFlashPage(FlashPowerCut* power = nullptr) : power_(power) { bytes_.fill(0xFF); }

  [[nodiscard]] std::size_t size() const override { return kBytes; }

  void read(std::size_t offset, std::span<std::uint8_t> out) const override {
    for (std::size_t i = 0; i < out.size() && offset + i < kBytes; ++i) {
      out[i] = bytes_[offset + i];
    }
  }

  IoStatus erase() override {
    if (!operate()) {
      return IoStatus::kError;
    }
    const std::size_t upto = cut_now_ ? kBytes / 2 : kBytes;
    for (std::size_t i = 0; i < upto; ++i) {
      bytes_[i] = 0xFF;
    }
    for (std::size_t u = 0; u < upto / kFlashProgramBytes; ++u) {
      programmed_[u] = false;
    }
    ++erases_;
    return cut_now_ ? IoStatus::kError : IoStatus::kOk;
  }

  IoStatus program(std::size_t offset,
                   std::span<const std::uint8_t, kFlashProgramBytes> unit) override {
    if (offset % kFlashProgramBytes != 0 || offset + kFlashProgramBytes > kBytes ||
        programmed_[offset / kFlashProgramBytes] || !operate()) {
      return IoStatus::kError;
    }
    const std::size_t upto = cut_now_ ? kFlashProgramBytes / 2 : kFlashProgramBytes;
    for (std::size_t i = 0; i < upto; ++i) {
      bytes_[offset + i] = static_cast<std::uint8_t>(bytes_[offset + i] & unit[i]);
    }
    programmed_[offset / kFlashProgramBytes] = true;
    ++programs_;
    return cut_now_ ? IoStatus::kError : IoStatus::kOk;
  }

  /// A stray bit flip (for the tests of a corrupt page).
  void flip(std::size_t offset, std::uint8_t mask) { bytes_[offset] ^= mask; }

  [[nodiscard]] std::uint32_t erases() const { return erases_; }
  [[nodiscard]] std::uint32_t programs() const { return programs_; }

 private:
  /// false: the power is off. Sets cut_now_ for the operation the cut hits.
  bool operate() {
    cut_now_ = false;
    return power_ == nullptr || power_->operate(cut_now_);
  }

  std::array<std::uint8_t, kBytes> bytes_{};
  std::array<bool, kBytes / kFlashProgramBytes> programmed_{};
  std::uint32_t erases_ = 0;
  std::uint32_t programs_ = 0;
  FlashPowerCut* power_;
  bool cut_now_ = false;
};

}  // namespace auv::hal
