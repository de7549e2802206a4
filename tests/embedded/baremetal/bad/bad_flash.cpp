// Known-bad image: a 300 KiB constant table, over the 256 KiB flash budget (but inside
// the 1 MiB region, so only the budget check can catch it).
#include <array>
#include <cstdint>

#include "firmware/app/baremetal/startup.hpp"

namespace {
constexpr std::size_t kEntries = 300 * 1024 / 4;
constexpr std::array<std::uint32_t, kEntries> make_table() {
  std::array<std::uint32_t, kEntries> t{};
  for (std::size_t i = 0; i < kEntries; ++i) {
    t[i] = static_cast<std::uint32_t>(i * 2654435761u);
  }
  return t;
}
constexpr std::array<std::uint32_t, kEntries> kTable = make_table();
}  // namespace

extern "C" int auv_app_main() {
  volatile std::size_t i = 1234;
  return static_cast<int>(kTable[i] & 0xFFu);
}
