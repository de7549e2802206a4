// The fixed-point core on the Cortex-M3 (QEMU mps2-an385, semihosting): reads the NavSample
// log named on the command line, replays it through the three controllers (fixed_replay.hpp)
// and prints one line per tick; exits 0 when every case ran through the whole log. The log's
// reading is the M4F replay's (firmware/app/baremetal/replay_log.hpp).
//
//   qemu-system-arm -M mps2-an385 -nographic -kernel auv_fixed_core_m3.elf
//       -semihosting-config enable=on,target=native,arg=replay,arg=<nav.bin>
#include <array>
#include <cstdint>

#include "firmware/app/baremetal/replay_log.hpp"
#include "firmware/app/baremetal/semihosting.hpp"
#include "firmware/app/baremetal/startup.hpp"
#include "tests/fixed/cortex_m3/fixed_replay.hpp"

namespace sh = auv::baremetal::semihosting;
namespace fr = auv::fixed_replay;
namespace replay = auv::baremetal::replay;

namespace {

// Static, not on the stack: the autopilot is 8 KiB and the stack is budgeted.
auv::core::Autopilot autopilot;

}  // namespace

extern "C" void auv_hard_fault_handler() noexcept {
  replay::fail("hard fault");
}

extern "C" int auv_app_main() {
  std::array<char, 256> cmdline{};
  const char* path = replay::log_path_or_fail(cmdline);
  for (int which = 0; which < fr::kCases; ++which) {
    (void)replay::replay_log(
        path,
        [which] {
          if (!fr::setup(autopilot, which)) {
            replay::fail("the autopilot refused the replay configuration");
          }
        },
        [which](std::uint32_t tick, std::span<const std::uint8_t, fr::kRecordBytes> record) {
          fr::Line line;
          fr::format(line, which, tick, autopilot.step(fr::decode(record)));
          sh::write(line.c_str());
        });
  }
  sh::write("DONE\n");
  sh::exit(true);
}
