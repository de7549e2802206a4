// Known-bad image: 40 KiB of static state, over the 32 KiB static RAM budget (but inside
// the 128 KiB region, so only the budget check can catch it).
#include <array>
#include <cstdint>

#include "firmware/app/baremetal/startup.hpp"

namespace {
std::array<std::uint8_t, 40 * 1024> log_buffer;
}

extern "C" int auv_app_main() {
  volatile std::uint8_t* p = log_buffer.data();
  for (std::size_t i = 0; i < log_buffer.size(); ++i) {
    p[i] = static_cast<std::uint8_t>(i);
  }
  return p[100];
}
