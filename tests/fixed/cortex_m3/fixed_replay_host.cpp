// The host twin of the Cortex-M3 replay (fixed_replay_main.cpp): the same log through the
// same fixed-point core, the same lines on stdout; with --compare <file>, exit 0 only when
// the target printed exactly these lines (bit-exact: both builds are integer arithmetic).
//
//   auv-fixed-replay <nav.bin> [--compare <target output>]
#include <array>
#include <cctype>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include "tests/fixed/cortex_m3/fixed_replay.hpp"

namespace fr = auv::fixed_replay;

int main(int argc, char** argv) {
  if (argc != 2 && !(argc == 4 && std::string(argv[2]) == "--compare")) {
    std::cerr << "usage: auv-fixed-replay <nav.bin> [--compare <target output>]\n";
    return 2;
  }
  std::ostringstream lines;
  for (int which = 0; which < fr::kCases; ++which) {
    std::ifstream in(argv[1], std::ios::binary);
    std::array<std::uint8_t, fr::kHeaderBytes> header{};
    if (!in.read(reinterpret_cast<char*>(header.data()), header.size()) ||
        fr::record_count(header) < 0) {
      std::cerr << "error: " << argv[1] << " is not a NavSample log\n";
      return 2;
    }
    static auv::core::Autopilot autopilot;
    if (!fr::setup(autopilot, which)) {
      std::cerr << "error: the autopilot refused the replay configuration\n";
      return 1;
    }
    std::array<std::uint8_t, fr::kRecordBytes> record{};
    for (std::uint32_t tick = 0; tick < fr::record_count(header); ++tick) {
      if (!in.read(reinterpret_cast<char*>(record.data()), record.size())) {
        std::cerr << "error: the log ends before its record count\n";
        return 2;
      }
      fr::Line line;
      fr::format(line, which, tick, autopilot.step(fr::decode(record)));
      lines << line.c_str();
    }
  }
  lines << "DONE\n";
  if (argc == 2) {
    std::cout << lines.str();
    return 0;
  }
  std::ifstream target(argv[3]);
  std::string expected_line;
  std::string got_line;
  std::istringstream expected(lines.str());
  int n = 0;
  while (std::getline(expected, expected_line)) {
    ++n;
    // The target's console may carry QEMU's own messages: skip lines that are not replay lines.
    do {
      if (!std::getline(target, got_line)) {
        std::cerr << "the target output ends at line " << n << "; expected: " << expected_line
                  << "\n";
        return 1;
      }
    } while (got_line.empty() ||
             (got_line != "DONE" && !std::isdigit(static_cast<unsigned char>(got_line[0])) &&
              got_line[0] != '-'));
    if (got_line != expected_line) {
      std::cerr << "line " << n << " differs: target '" << got_line << "', host '" << expected_line
                << "'\n";
      return 1;
    }
  }
  std::cout << "the Cortex-M3 printed the host's " << n << " lines exactly\n";
  return 0;
}
