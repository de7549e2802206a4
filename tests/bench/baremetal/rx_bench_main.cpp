// Instructions per verified frame on the bare-metal targets (issue 13 part 2, "Cost"),
// counted on QEMU with -icount as tests/fixed/cortex_m3/step_bench_main.cpp does: each guest
// instruction advances the virtual clock by 2^shift ns, SysTick counts that clock, and a
// loop of known length calibrates ticks per instruction. Built for the Cortex-M4F (mps2-an386)
// and the Cortex-M3 (mps2-an385) by their presets.
//
//   qemu-system-arm -M mps2-an386 -icount shift=6 -nographic -kernel auv_rx_bench.elf
//       -semihosting-config enable=on,target=native
// prints, per job, "<job> ticks <SysTick ticks> count <times done>", then "calibration
// ticks <ticks of 10^6 instructions>"; instructions per job = ticks x 10^6 / calibration /
// count (tests/bench/rx_bench_qemu.sh). Every NAV group must verify, and the tags must be
// the host's: the bench fails otherwise (a functional test on the target, in CTest).
#include <array>
#include <cstdint>

#include "firmware/app/baremetal/semihosting.hpp"
#include "firmware/crypto/cmac.hpp"
#include "firmware/protocol/integer_scaling.hpp"
#include "firmware/protocol/messages.hpp"
#include "firmware/protocol/rx_checker.hpp"
#include "firmware/protocol/tx_sequencer.hpp"
#include "hal/loopback/ram_freshness_store.hpp"
#include "tests/bench/baremetal/systick_count.hpp"
#include "tests/fixed/cortex_m3/replay_io.hpp"
#include "tests/support/bus_key.hpp"

namespace sh = auv::baremetal::semihosting;
namespace p = auv::protocol;

namespace systick = auv::bench::systick;

namespace {

constexpr std::uint32_t kGroups = 64;
constexpr std::uint32_t kBlocks = 200;
constexpr std::size_t kMaxGroupFrames = 10;  // SYNC, seven NAV parts, NAV_FRESHNESS, seal

struct Group {
  std::array<p::CanFrame, kMaxGroupFrames> frames{};
  std::size_t count = 0;
};

std::array<Group, kGroups> groups;
auv::hal::RamFreshnessStore sender_store;
auv::hal::RamFreshnessStore receiver_store;
volatile std::uint32_t sink = 0;

[[noreturn]] void fail(const char* why) {
  sh::write("BENCH FAILED: ");
  sh::write(why);
  sh::write("\n");
  sh::exit(false);
}

void report(const char* job, std::uint64_t ticks, std::uint64_t count) {
  auv::fixed_replay::Line line;
  line.text(job);
  line.text(" ticks ");
  line.integer(static_cast<std::int64_t>(ticks));
  line.text(" count ");
  line.integer(static_cast<std::int64_t>(count));
  line.text("\n");
  sh::write(line.c_str());
}

/// One tick's NAV group, encoded and sealed; returns the SysTick ticks it took.
std::uint32_t seal_group(p::TxSequencer& tx, std::uint32_t k, Group& g) {
  // Values that move with k, made in integers (no float arithmetic: the Cortex-M3 build of
  // this image is checked to link no soft-float helper, so the protocol's is measured alone).
  const auto moving = [k](std::int64_t hundredths) {
    return p::steps_to_float(hundredths + static_cast<std::int64_t>(k), 100);
  };
  const p::NavPosition position{moving(1000), moving(-500), true};
  const p::NavDepth depth{moving(2000), true};
  const p::NavAttitude attitude{0.01f, -0.02f, moving(100), true};
  const std::uint32_t start = systick::now();
  g.count = 0;
  g.frames[g.count++] = tx.encode(p::Sync{k}).frame;
  g.frames[g.count++] = tx.encode(position).frame;
  g.frames[g.count++] = tx.encode(depth).frame;
  g.frames[g.count++] = tx.encode(attitude).frame;
  g.frames[g.count++] = tx.encode(p::NavBodyVelocity{1.5f, 0.01f, -0.02f, true}).frame;
  g.frames[g.count++] = tx.encode(p::NavBodyRates{0.001f, 0.002f, 0.01f, true}).frame;
  g.frames[g.count++] = tx.encode(p::NavGroundVelocity{1.2f, 0.8f, 0.05f, true}).frame;
  g.frames[g.count++] = tx.encode(p::NavOrigin{0.0f, 0.0f, true}).frame;
  const p::SealFrames sealed = tx.seal(p::ids::kNavSeal);
  const std::uint32_t end = systick::now();
  for (const p::CanFrame& f : sealed) {
    g.frames[g.count++] = f;
  }
  if (sealed.empty()) {
    fail("the sender refused to seal");
  }
  return systick::elapsed(start, end);
}

}  // namespace

extern "C" void auv_hard_fault_handler() noexcept {
  fail("hard fault");
}

extern "C" int auv_app_main() {
  systick::start();
  const std::uint64_t calibration_ticks = systick::calibration(500);

  const auv::crypto::CmacKey key(auv::test::kTestBusKeyBytes);
  // One AES-128 block (bit planes: what every tag uses), and the CMAC of 12 bytes (a
  // frame's data id, 8 bytes and 2 of freshness: one frame authenticated alone).
  auv::crypto::AesBlock block{};
  std::uint64_t aes_ticks = 0;
  for (std::uint32_t k = 0; k < kBlocks; ++k) {
    const std::uint32_t start = systick::now();
    block = key.cipher().encrypt(block);
    aes_ticks += systick::elapsed(start, systick::now());
  }
  std::array<std::uint8_t, 12> message{};
  std::uint64_t cmac_ticks = 0;
  for (std::uint32_t k = 0; k < kBlocks; ++k) {
    message[0] = static_cast<std::uint8_t>(k);
    const std::uint32_t start = systick::now();
    const auv::crypto::AesBlock tag = auv::crypto::aes_cmac(key, message);
    cmac_ticks += systick::elapsed(start, systick::now());
    sink = sink + tag[0];
  }
  // RFC 4493 example 2 (16 bytes): the target's CMAC is the standard's.
  constexpr std::array<std::uint8_t, 16> kRfcKey{0x2b, 0x7e, 0x15, 0x16, 0x28, 0xae, 0xd2, 0xa6,
                                                 0xab, 0xf7, 0x15, 0x88, 0x09, 0xcf, 0x4f, 0x3c};
  constexpr std::array<std::uint8_t, 16> kRfcMessage{0x6b, 0xc1, 0xbe, 0xe2, 0x2e, 0x40,
                                                     0x9f, 0x96, 0xe9, 0x3d, 0x7e, 0x11,
                                                     0x73, 0x93, 0x17, 0x2a};
  constexpr std::array<std::uint8_t, 16> kRfcTag{0x07, 0x0a, 0x16, 0xb4, 0x6b, 0x4d, 0x41, 0x44,
                                                 0xf7, 0x9b, 0xdd, 0x9d, 0xd0, 0x4a, 0x28, 0x7c};
  const auv::crypto::CmacKey rfc_key(kRfcKey);
  if (auv::crypto::aes_cmac(rfc_key, kRfcMessage) != kRfcTag) {
    fail("RFC 4493 example 2: the CMAC differs");
  }

  p::TxSequencer tx(key, sender_store, p::Node::Sim);
  std::uint64_t seal_ticks = 0;
  for (std::uint32_t k = 0; k < kGroups; ++k) {
    seal_ticks += seal_group(tx, k, groups[k]);
  }
  p::RxChecker rx(key, receiver_store, p::Node::Autopilot);
  std::uint64_t verify_ticks = 0;
  std::uint64_t frames = 0;
  std::uint32_t accepted = 0;
  for (const Group& g : groups) {
    const std::uint32_t start = systick::now();
    p::RxStatus status = p::RxStatus::kUnknownId;
    for (std::size_t i = 0; i < g.count; ++i) {
      status = rx.check(g.frames[i]);
    }
    verify_ticks += systick::elapsed(start, systick::now());
    frames += g.count;
    accepted += status == p::RxStatus::kOk ? 1u : 0u;
  }
  if (accepted != kGroups || rx.counters().rejected() != 0) {
    fail("a NAV group did not verify");
  }
  report("aes_block", aes_ticks, kBlocks);
  report("cmac_12_bytes", cmac_ticks, kBlocks);
  report("nav_group_sealed", seal_ticks, kGroups);
  report("nav_group_verified", verify_ticks, kGroups);
  report("frames_verified", verify_ticks, frames);
  report("calibration", calibration_ticks, 1);
  sh::exit(true);
}
