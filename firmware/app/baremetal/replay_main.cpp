// Replay image (QEMU mps2-an386 with semihosting): reads the NavSample log named on the
// command line, runs every sample through the autopilot, prints one ACT line per tick
// (replay_line.hpp) and exits 0 when the whole log was replayed.
//
//   qemu-system-arm -M mps2-an386 -nographic -kernel auv_replay_m4.elf
//       -semihosting-config enable=on,target=native,arg=replay,arg=<nav.bin>
#include <cstdint>

#include "firmware/app/baremetal/nav_record.hpp"
#include "firmware/app/baremetal/replay_line.hpp"
#include "firmware/app/baremetal/replay_log.hpp"
#include "firmware/app/baremetal/replay_setup.hpp"
#include "firmware/app/baremetal/semihosting.hpp"
#include "firmware/app/baremetal/startup.hpp"

namespace sh = auv::baremetal::semihosting;
namespace rec = auv::baremetal::nav_record;
namespace replay = auv::baremetal::replay;

namespace {

// Static, not on the stack: the autopilot is a few KiB and the stack is budgeted.
auv::core::Autopilot autopilot;

}  // namespace

extern "C" void auv_hard_fault_handler() noexcept {
  replay::fail("hard fault");
}

extern "C" int auv_app_main() {
  replay::run(
      [] {
        if (!auv::baremetal::setup_replay(autopilot)) {
          replay::fail("the autopilot refused the replay configuration");
        }
      },
      [](std::uint32_t tick, std::span<const std::uint8_t, rec::kRecordBytes> record) {
        const auv::core::AutopilotOutput out = autopilot.step(rec::decode(record));
        auv::baremetal::LineBuilder line;
        auv::baremetal::format_replay_line(line, tick, out);
        sh::write(line.c_str());
      });
}
