// Counting instructions on QEMU with -icount (tests/fixed/cortex_m3/step_bench_main.cpp,
// tests/bench/baremetal/rx_bench_main.cpp): each guest instruction advances the virtual
// clock by 2^shift ns, SysTick (ARMv7-M, a 24-bit down counter on the processor clock)
// counts that clock, and a loop of known length calibrates ticks per instruction.
#pragma once

#include <cstdint>

namespace auv::bench::systick {

inline volatile std::uint32_t& csr = *reinterpret_cast<volatile std::uint32_t*>(0xE000E010u);
inline volatile std::uint32_t& rvr = *reinterpret_cast<volatile std::uint32_t*>(0xE000E014u);
inline volatile std::uint32_t& cvr = *reinterpret_cast<volatile std::uint32_t*>(0xE000E018u);

/// Runs SysTick free on the processor clock, no interrupt.
inline void start() {
  rvr = 0xFFFFFFu;
  cvr = 0u;
  csr = 0x5u;
}

/// The current count (it counts down).
[[nodiscard]] inline std::uint32_t now() {
  return cvr;
}

/// Ticks from start to end (less than 2^24 apart).
[[nodiscard]] inline std::uint32_t elapsed(std::uint32_t start, std::uint32_t end) {
  return (start - end) & 0xFFFFFFu;
}

/// Ticks of `thousands` x 1000 iterations of a two-instruction loop (subs, bne).
[[nodiscard]] inline std::uint64_t calibration(std::uint32_t thousands) {
  std::uint64_t total = 0;
  for (std::uint32_t k = 0; k < thousands; ++k) {
    const std::uint32_t begin = cvr;
    std::uint32_t n = 1000;
    __asm volatile("1: subs %0, %0, #1\n\tbne 1b" : "+r"(n) : : "cc");
    total += elapsed(begin, cvr);
  }
  return total;
}

}  // namespace auv::bench::systick
