// What the replay images share (the Cortex-M4F's float core, replay_main.cpp, and the
// Cortex-M3's fixed-point core, tests/fixed/cortex_m3/fixed_replay_main.cpp): the log file
// named on the semihosting command line, its header checked, its records read one by one,
// and a failure reported as one line and a non-zero exit. Bytes only: no core type, no
// floating point.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "firmware/app/baremetal/nav_log_bytes.hpp"
#include "firmware/app/baremetal/semihosting.hpp"

namespace auv::baremetal::replay {

using nav_log::kHeaderBytes;
using nav_log::kRecordBytes;

/// "REPLAY FAILED: <why>" and exit 1.
[[noreturn]] inline void fail(const char* why) {
  semihosting::write("REPLAY FAILED: ");
  semihosting::write(why);
  semihosting::write("\n");
  semihosting::exit(false);
}

/// The second word of the semihosting command line ("replay <path>"), in `cmdline`.
inline const char* path_argument(std::array<char, 256>& cmdline) {
  if (!semihosting::command_line(cmdline)) {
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

/// The log's path (path_argument); fails (exit 1) when the command line names none.
inline const char* log_path_or_fail(std::array<char, 256>& cmdline) {
  const char* path = path_argument(cmdline);
  if (path == nullptr) {
    fail("no log file on the semihosting command line");
  }
  return path;
}

/// "DONE <count>" and exit 0: the whole log was replayed.
[[noreturn]] inline void done(std::uint32_t count) {
  std::array<char, 16> line{};  // "DONE " + up to 10 digits + "\n" + NUL
  std::array<char, 10> digits{};
  std::size_t n = 0;
  do {
    digits[n++] = static_cast<char>('0' + count % 10u);
    count /= 10u;
  } while (count != 0u);
  std::size_t at = 0;
  for (const char c : {'D', 'O', 'N', 'E', ' '}) {
    line[at++] = c;
  }
  while (n > 0) {
    line[at++] = digits[--n];
  }
  line[at] = '\n';
  semihosting::write(line.data());
  semihosting::exit(true);
}

/// Reads the log at `path` through: on_start() before the first record (configure), then
/// on_record(tick, record) for each. Fails (exit 1) on a missing file, a bad header or a
/// short log. Returns the record count.
template <class OnStart, class OnRecord>
std::uint32_t replay_log(const char* path, OnStart&& on_start, OnRecord&& on_record) {
  const int file = semihosting::open_for_reading(path);
  if (file < 0) {
    fail("cannot open the log file");
  }
  const auto read_exactly = [file](std::span<std::uint8_t> buffer) {
    return semihosting::read(file, buffer) == static_cast<int>(buffer.size());
  };
  std::array<std::uint8_t, kHeaderBytes> header{};
  if (!read_exactly(header)) {
    fail("log shorter than its header");
  }
  const std::int64_t count = nav_log::record_count(header);
  if (count < 0) {
    fail("not a NavSample log (magic or record size)");
  }
  on_start();
  std::array<std::uint8_t, kRecordBytes> record{};
  for (std::uint32_t tick = 0; tick < static_cast<std::uint32_t>(count); ++tick) {
    if (!read_exactly(record)) {
      fail("log ends before its record count");
    }
    on_record(tick, std::span<const std::uint8_t, kRecordBytes>(record));
  }
  semihosting::close(file);
  return static_cast<std::uint32_t>(count);
}

/// A replay image's whole main: the log named on the command line through replay_log,
/// then done(count).
template <class OnStart, class OnRecord>
[[noreturn]] void run(OnStart&& on_start, OnRecord&& on_record) {
  std::array<char, 256> cmdline{};
  done(replay_log(log_path_or_fail(cmdline), on_start, on_record));
}

}  // namespace auv::baremetal::replay
