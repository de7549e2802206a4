// One line of replay output per tick, written the same way by the target and the host so
// that equal outputs give equal text:
//
//   ACT <tick> <status> <rpm_port> <rpm_stbd> <rudder> <stern> | <same, decimal>
//
// The first four values are the float32 bit patterns in hex (exact, what the comparison
// reads); the decimal copy (6 places, [rpm] and [rad]) is for people. No printf: newlib's
// pulls in malloc and the locale machinery.
#pragma once

#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>

#include "firmware/core/autopilot/autopilot.hpp"

namespace auv::baremetal {

class LineBuilder {
 public:
  static constexpr std::size_t kCapacity = 160;

  void text(const char* s) {
    while (*s != '\0') {
      put(*s++);
    }
  }
  void unsigned_decimal(std::uint32_t value) {
    std::array<char, 10> digits{};
    std::size_t n = 0;
    do {
      digits[n++] = static_cast<char>('0' + value % 10);
      value /= 10;
    } while (value != 0);
    while (n > 0) {
      put(digits[--n]);
    }
  }
  void hex32(std::uint32_t value) {
    constexpr char kHex[] = "0123456789abcdef";
    for (int shift = 28; shift >= 0; shift -= 4) {
      put(kHex[(value >> shift) & 0xFu]);
    }
  }
  /// Fixed point with 6 decimals; |value| >= 4e9 and NaN print "nan". 32-bit integer
  /// arithmetic only (64-bit division would link libgcc's, which has an unwind entry).
  void decimal6(float value) {
    const double v = static_cast<double>(value);
    const double magnitude = v < 0 ? -v : v;
    if (!(magnitude < 4.0e9)) {
      text("nan");
      return;
    }
    auto whole = static_cast<std::uint32_t>(magnitude);
    auto micro = static_cast<std::uint32_t>((magnitude - static_cast<double>(whole)) * 1e6 + 0.5);
    if (micro >= 1000000u) {  // rounded up into the next whole number
      micro -= 1000000u;
      whole += 1u;
    }
    if (v < 0 && (whole != 0u || micro != 0u)) {
      put('-');
    }
    unsigned_decimal(whole);
    put('.');
    for (std::uint32_t div = 100000u; div > 0; div /= 10) {
      put(static_cast<char>('0' + (micro / div) % 10));
    }
  }
  /// The NUL-terminated text so far.
  [[nodiscard]] const char* c_str() {
    buffer_[length_] = '\0';
    return buffer_.data();
  }

 private:
  void put(char c) {
    if (length_ + 1 < kCapacity) {  // keep room for the NUL; a full line is cut, not overrun
      buffer_[length_++] = c;
    }
  }
  std::array<char, kCapacity> buffer_{};
  std::size_t length_ = 0;
};

#if !defined(AUV_CORE_FIXED)  // the float core's replay (the fixed one has its own lines)
/// The replay line of one tick, ending in '\n'.
inline void format_replay_line(LineBuilder& line, std::uint32_t tick,
                               const core::AutopilotOutput& out) {
  const core::ActuatorCommand& c = out.command;
  const float values[4] = {c.rpm_port, c.rpm_stbd, c.rudder_rad, c.stern_rad};
  line.text("ACT ");
  line.unsigned_decimal(tick);
  line.text(" ");
  line.unsigned_decimal(static_cast<std::uint32_t>(out.status));
  for (const float v : values) {
    line.text(" ");
    line.hex32(std::bit_cast<std::uint32_t>(v));
  }
  line.text(" |");
  for (const float v : values) {
    line.text(" ");
    line.decimal6(v);
  }
  line.text("\n");
}
#endif

}  // namespace auv::baremetal
