// Known-bad image: recursion (no stack bound) and a 12 KiB frame (over the 8 KiB stack).
// The image check must reject both.
#include <array>
#include <cstdint>

#include "firmware/app/baremetal/startup.hpp"

namespace {

// Two calls per level: the compiler cannot turn this into a loop.
[[gnu::noinline]] int fib(int n) {
  return n < 2 ? n : fib(n - 1) + fib(n - 2);
}

[[gnu::noinline]] int big_frame(int seed) {
  std::array<volatile std::uint8_t, 12 * 1024> scratch;
  for (std::size_t i = 0; i < scratch.size(); ++i) {
    scratch[i] = static_cast<std::uint8_t>(seed + static_cast<int>(i));
  }
  return scratch[77];
}

}  // namespace

extern "C" int auv_app_main() {
  volatile int n = 5;
  return fib(n) + big_frame(n);
}
