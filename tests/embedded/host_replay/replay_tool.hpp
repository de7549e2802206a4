// What the host halves of the target replays share (auv-nav-replay, auv-node-replay): their
// command line, the reading of the target's tagged lines and of the tolerance file.
#pragma once

#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "tests/embedded/host_replay/nav_log_file.hpp"

namespace auv::test {

struct ReplayArgs {
  const char* log = nullptr;        ///< the NavSample log
  const char* target = nullptr;     ///< the target's output (comparing)
  const char* tolerance = nullptr;  ///< the bounds file (comparing)
  [[nodiscard]] bool comparing() const { return target != nullptr; }
};

/// "<nav.bin> [--compare <target.txt> --tolerance <t.txt>]"; prints the usage and gives
/// nothing for anything else.
inline std::optional<ReplayArgs> parse_replay_args(int argc, char** argv, const char* tool) {
  if (argc == 2) {
    return ReplayArgs{argv[1], nullptr, nullptr};
  }
  if (argc == 6 && std::strcmp(argv[2], "--compare") == 0 &&
      std::strcmp(argv[4], "--tolerance") == 0) {
    return ReplayArgs{argv[1], argv[3], argv[5]};
  }
  std::fprintf(stderr, "usage: %s <nav.bin> [--compare <target.txt> --tolerance <t.txt>]\n", tool);
  return std::nullopt;
}

/// Calls on_line(words) for each line of path whose first word is tag, the rest of the
/// line in words; stops at the first on_line that returns false. `done` says whether a
/// closing "DONE" line came. False when the file cannot be read or on_line refused a line.
template <class OnLine>
bool read_tagged_lines(const char* path, const char* tag, bool& done, OnLine&& on_line) {
  std::ifstream in(path);
  if (!in) {
    return false;
  }
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream words(line);
    std::string first;
    words >> first;
    done = done || first == "DONE";
    if (first == tag && !on_line(words)) {
      return false;
    }
  }
  return true;
}

/// "<name> <bound>" lines ('#' starts a comment line).
template <class Bound>
std::map<std::string, Bound> read_bounds(const char* path) {
  std::map<std::string, Bound> bounds;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') {
      continue;
    }
    std::istringstream words(line);
    std::string name;
    Bound bound{};
    if (words >> name >> bound) {
      bounds[name] = bound;
    }
  }
  return bounds;
}

/// A replay tool's main: the log through replay(samples, print) (the host's ticks; printed
/// when not comparing), then compare(host, target, tolerance) when asked. Exit 2 on a bad
/// command line, 1 on an unreadable log, a refused setup (`refused` says which) or a
/// failed comparison.
template <class Replay, class Compare>
int replay_tool_main(int argc, char** argv, const char* tool, const char* refused, Replay&& replay,
                     Compare&& compare) {
  const std::optional<ReplayArgs> args = parse_replay_args(argc, argv, tool);
  if (!args) {
    return 2;
  }
  std::vector<core::NavSample> samples;
  if (!read_nav_log(args->log, samples)) {
    std::fprintf(stderr, "error: %s is not a complete NavSample log\n", args->log);
    return 1;
  }
  const auto host = replay(samples, !args->comparing());
  if (host.size() != samples.size()) {
    std::fprintf(stderr, "error: %s\n", refused);
    return 1;
  }
  return args->comparing() ? compare(host, args->target, args->tolerance) : 0;
}

}  // namespace auv::test
