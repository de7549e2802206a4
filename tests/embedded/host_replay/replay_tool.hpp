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

}  // namespace auv::test
