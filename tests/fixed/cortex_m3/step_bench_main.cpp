// Instructions per autopilot step on the Cortex-M3, counted on QEMU mps2-an385 with
// -icount (each guest instruction advances the virtual clock by 2^shift ns, and SysTick
// counts that clock): the recorded paper mission, 200 warm-up steps, then 3000 timed steps,
// adaptive (tuned) and baseline. Compiled twice: against the fixed-point core
// (auv_fixed_bench_m3) and against the float core, whose float operations run in libgcc's
// soft-float helpers (auv_float_bench_m3): the price of float on a CPU without FPU.
//
//   qemu-system-arm -M mps2-an385 -icount shift=6 -nographic -kernel <image>
//       -semihosting-config enable=on,target=native,arg=bench,arg=<nav.bin>
// prints "<kind> ticks <SysTick ticks of 3000 steps> calibration <ticks of 3000 x 1000
// two-instruction loop iterations>"; instructions per step = ticks x 2000 / calibration.
#include <array>
#include <cstdint>

#include "firmware/app/baremetal/semihosting.hpp"
#include "firmware/core/autopilot/autopilot.hpp"
#include "firmware/core/guidance/paper_mission.hpp"
#include "tests/bench/baremetal/systick_count.hpp"
#include "tests/fixed/cortex_m3/replay_io.hpp"

#if defined(AUV_CORE_FIXED)
#include "tests/fixed/cortex_m3/fixed_replay.hpp"
#else
#include "firmware/app/baremetal/nav_record.hpp"
#endif

namespace sh = auv::baremetal::semihosting;
namespace fr = auv::fixed_replay;
using namespace auv::core;

namespace systick = auv::bench::systick;

namespace {

constexpr std::uint32_t kWarmUp = 200;
constexpr std::uint32_t kSteps = 3000;

Autopilot autopilot;
volatile std::int32_t sink = 0;

[[noreturn]] void fail(const char* why) {
  sh::write("BENCH FAILED: ");
  sh::write(why);
  sh::write("\n");
  sh::exit(false);
}

NavSample decode(std::span<const std::uint8_t, fr::kRecordBytes> record) {
#if defined(AUV_CORE_FIXED)
  return fr::decode(record);
#else
  return auv::baremetal::nav_record::decode(record);
#endif
}

std::uint64_t run(const char* path, ControllerKind kind) {
  const int file = sh::open_for_reading(path);
  std::array<std::uint8_t, fr::kHeaderBytes> header{};
  if (file < 0 || sh::read(file, header) != static_cast<int>(header.size()) ||
      fr::record_count(header) < kWarmUp + kSteps) {
    fail("cannot read the log");
  }
  const guidance::SegmentResult spiral = guidance::make_paper_spiral();
  if (autopilot.configure(AutopilotConfig::make(kind, GainPreset::kTuned)) != AutopilotError::kOk ||
      autopilot.set_path({&spiral.segment, 1}) != AutopilotError::kOk) {
    fail("configuration refused");
  }
  std::array<std::uint8_t, fr::kRecordBytes> record{};
  std::uint64_t total = 0;
  for (std::uint32_t k = 0; k < kWarmUp + kSteps; ++k) {
    if (sh::read(file, record) != static_cast<int>(record.size())) {
      fail("log too short");
    }
    const NavSample nav = decode(record);
    const std::uint32_t start = systick::now();
    const AutopilotOutput out = autopilot.step(nav);
    const std::uint32_t end = systick::now();
    if (k >= kWarmUp) {
      total += systick::elapsed(start, end);
    }
    sink = static_cast<std::int32_t>(out.status);
  }
  sh::close(file);
  return total;
}

void report(const char* kind, std::uint64_t ticks, std::uint64_t calibration_ticks) {
  fr::Line line;
  line.text(kind);
  line.text(" ticks ");
  line.integer(static_cast<std::int64_t>(ticks));
  line.text(" calibration ");
  line.integer(static_cast<std::int64_t>(calibration_ticks));
  line.text("\n");
  sh::write(line.c_str());
}

}  // namespace

extern "C" void auv_hard_fault_handler() noexcept {
  fail("hard fault");
}

extern "C" int auv_app_main() {
  std::array<char, 256> cmdline{};
  if (!sh::command_line(cmdline)) {
    fail("no command line");
  }
  const char* path = cmdline.data();
  while (*path != '\0' && *path != ' ') {
    ++path;
  }
  while (*path == ' ') {
    ++path;
  }
  systick::start();
  const std::uint64_t calibration_ticks = systick::calibration(kSteps);
  report("adaptive", run(path, ControllerKind::kAdaptive), calibration_ticks);
  report("baseline", run(path, ControllerKind::kBaseline), calibration_ticks);
  sh::exit(true);
}
