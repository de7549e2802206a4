// Replay image (QEMU mps2-an386 with semihosting): reads the NavSample log named on the
// command line, runs every sample through the autopilot, prints one ACT line per tick
// (replay_line.hpp) and exits 0 when the whole log was replayed.
//
//   qemu-system-arm -M mps2-an386 -nographic -kernel auv_replay_m4.elf
//       -semihosting-config enable=on,target=native,arg=replay,arg=<nav.bin>
#include <array>
#include <cstdint>

#include "firmware/app/baremetal/nav_record.hpp"
#include "firmware/app/baremetal/replay_line.hpp"
#include "firmware/app/baremetal/replay_setup.hpp"
#include "firmware/app/baremetal/semihosting.hpp"
#include "firmware/app/baremetal/startup.hpp"

namespace sh = auv::baremetal::semihosting;
namespace rec = auv::baremetal::nav_record;

namespace {

// Static, not on the stack: the autopilot is a few KiB and the stack is budgeted.
auv::core::Autopilot autopilot;

[[noreturn]] void fail(const char* why) {
  sh::write("REPLAY FAILED: ");
  sh::write(why);
  sh::write("\n");
  sh::exit(false);
}

// The second word of the command line ("replay <path>").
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
  const int file = sh::open_for_reading(path);
  if (file < 0) {
    fail("cannot open the log file");
  }
  std::array<std::uint8_t, rec::kHeaderBytes> header_bytes{};
  if (!read_exactly(file, header_bytes)) {
    fail("log shorter than its header");
  }
  const rec::Header header = rec::decode_header(header_bytes);
  if (!header.ok) {
    fail("not a NavSample log (magic or record size)");
  }
  if (!auv::baremetal::setup_replay(autopilot)) {
    fail("the autopilot refused the replay configuration");
  }
  std::array<std::uint8_t, rec::kRecordBytes> record{};
  for (std::uint32_t tick = 0; tick < header.count; ++tick) {
    if (!read_exactly(file, record)) {
      fail("log ends before its record count");
    }
    const auv::core::AutopilotOutput out = autopilot.step(rec::decode(record));
    auv::baremetal::LineBuilder line;
    auv::baremetal::format_replay_line(line, tick, out);
    sh::write(line.c_str());
  }
  sh::close(file);
  auv::baremetal::LineBuilder done;
  done.text("DONE ");
  done.unsigned_decimal(header.count);
  done.text("\n");
  sh::write(done.c_str());
  sh::exit(true);
}
