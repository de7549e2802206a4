// The fixed-point core on the Cortex-M3 (QEMU mps2-an385, semihosting): reads the NavSample
// log named on the command line, replays it through the three controllers (fixed_replay.hpp)
// and prints one line per tick; exits 0 when every case ran through the whole log.
//
//   qemu-system-arm -M mps2-an385 -nographic -kernel auv_fixed_core_m3.elf
//       -semihosting-config enable=on,target=native,arg=replay,arg=<nav.bin>
#include <array>
#include <cstdint>

#include "firmware/app/baremetal/semihosting.hpp"
#include "tests/fixed/cortex_m3/fixed_replay.hpp"

namespace sh = auv::baremetal::semihosting;
namespace fr = auv::fixed_replay;

namespace {

// Static, not on the stack: the autopilot is 5.7 KiB and the stack is budgeted.
auv::core::Autopilot autopilot;

[[noreturn]] void fail(const char* why) {
  sh::write("REPLAY FAILED: ");
  sh::write(why);
  sh::write("\n");
  sh::exit(false);
}

const char* path_argument(std::array<char, 256>& cmdline) {
  if (!sh::command_line(cmdline)) {
    return nullptr;
  }
  char* p = cmdline.data();
  while (*p != '\0' && *p != ' ') {
    ++p;
  }
  while (*p == ' ') {
    ++p;
  }
  return *p == '\0' ? nullptr : p;
}

bool read_exactly(int handle, std::span<std::uint8_t> buffer) {
  return sh::read(handle, buffer) == static_cast<int>(buffer.size());
}

}  // namespace

extern "C" void auv_hard_fault_handler() noexcept {
  fail("hard fault");
}

extern "C" int auv_app_main() {
  std::array<char, 256> cmdline{};
  const char* path = path_argument(cmdline);
  if (path == nullptr) {
    fail("no log file on the semihosting command line");
  }
  for (int which = 0; which < fr::kCases; ++which) {
    const int file = sh::open_for_reading(path);
    if (file < 0) {
      fail("cannot open the log file");
    }
    std::array<std::uint8_t, fr::kHeaderBytes> header{};
    if (!read_exactly(file, header)) {
      fail("log shorter than its header");
    }
    const std::int64_t count = fr::record_count(header);
    if (count < 0) {
      fail("not a NavSample log (magic or record size)");
    }
    if (!fr::setup(autopilot, which)) {
      fail("the autopilot refused the replay configuration");
    }
    std::array<std::uint8_t, fr::kRecordBytes> record{};
    for (std::uint32_t tick = 0; tick < count; ++tick) {
      if (!read_exactly(file, record)) {
        fail("log ends before its record count");
      }
      fr::Line line;
      fr::format(line, which, tick, autopilot.step(fr::decode(record)));
      sh::write(line.c_str());
    }
    sh::close(file);
  }
  sh::write("DONE\n");
  sh::exit(true);
}
