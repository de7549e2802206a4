// Node replay image (QEMU mps2-an386 with semihosting; issue 12: the paper mission through
// the node on the target): the recorded paper mission's navigation, sample by sample, goes
// to the node as the bench sends it (six NAV frames, SYNC, the NAV seal, on a loopback bus
// in lockstep: tests/embedded/node_harness.hpp), the node verifies, steps the autopilot and
// sends its commands; one NODE line per tick (node_replay_line.hpp) carries the node's mode
// and its ACT_COMMAND frame. The host runs the same (auv-node-replay) and compares.
//
//   qemu-system-arm -M mps2-an386 -nographic -kernel auv_node_replay_m4.elf
//       -semihosting-config enable=on,target=native,arg=replay,arg=<nav.bin>
#include <cstdint>

#include "firmware/app/baremetal/nav_record.hpp"
#include "firmware/app/baremetal/replay_log.hpp"
#include "firmware/app/baremetal/semihosting.hpp"
#include "firmware/app/baremetal/startup.hpp"
#include "tests/embedded/node_harness.hpp"
#include "tests/embedded/node_replay_line.hpp"

namespace sh = auv::baremetal::semihosting;
namespace rec = auv::baremetal::nav_record;
namespace replay = auv::baremetal::replay;

namespace {

// Static: the node and the bench side are most of the RAM, and the stack is budgeted.
auv::test::NodeHarness harness;

}  // namespace

extern "C" void auv_hard_fault_handler() noexcept {
  replay::fail("hard fault");
}

extern "C" int auv_app_main() {
  replay::run(
      [] {
        if (!harness.start(auv::node::NodeParameters{})) {
          replay::fail("the node did not boot into RUN");
        }
      },
      [](std::uint32_t tick, std::span<const std::uint8_t, rec::kRecordBytes> record) {
        (void)harness.tick(rec::decode(record));
        auv::baremetal::LineBuilder line;
        auv::test::format_node_line(line, tick, harness.node().mode(), harness.last_act_frame());
        sh::write(line.c_str());
      });
}
