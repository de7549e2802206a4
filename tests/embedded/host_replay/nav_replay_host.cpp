// auv-nav-replay: the host side of the Cortex-M4 replay. Runs a NavSample log through the
// autopilot exactly as the target image does (replay_setup.hpp) and either prints the
// same ACT lines (replay_line.hpp) or compares them with the target's output.
//
//   auv-nav-replay <nav.bin>                                       print the host's lines
//   auv-nav-replay <nav.bin> --compare <target.txt> --tolerance <t.txt>   compare, exit 0/1
//
// The tolerance file holds one line per channel: "<channel> <absolute bound>", channels
// rpm_port rpm_stbd rudder_rad stern_rad. The comparison reads the target's values from
// the hex bit patterns, so nothing is lost to printing.
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "firmware/app/baremetal/nav_record.hpp"
#include "firmware/app/baremetal/replay_line.hpp"
#include "firmware/app/baremetal/replay_setup.hpp"
#include "tests/embedded/host_replay/nav_log_file.hpp"
#include "tests/embedded/host_replay/replay_tool.hpp"

namespace {

constexpr std::array<const char*, 4> kChannels = {"rpm_port", "rpm_stbd", "rudder_rad",
                                                  "stern_rad"};

struct Tick {
  std::uint32_t status = 0;
  std::array<float, 4> values{};
};

std::vector<Tick> replay(const std::vector<auv::core::NavSample>& samples, bool print) {
  auv::core::Autopilot autopilot;
  std::vector<Tick> ticks;
  if (!auv::baremetal::setup_replay(autopilot)) {
    return ticks;
  }
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const auv::core::AutopilotOutput out = autopilot.step(samples[i]);
    const auv::core::ActuatorCommand& c = out.command;
    ticks.push_back({static_cast<std::uint32_t>(out.status),
                     {c.rpm_port, c.rpm_stbd, c.rudder_rad, c.stern_rad}});
    if (print) {
      auv::baremetal::LineBuilder line;
      auv::baremetal::format_replay_line(line, static_cast<std::uint32_t>(i), out);
      std::fputs(line.c_str(), stdout);
    }
  }
  return ticks;
}

// The target's ACT lines; `done` is set by its closing "DONE <n>" line.
bool read_target(const char* path, std::vector<Tick>& ticks, bool& done) {
  return auv::test::read_tagged_lines(path, "ACT", done, [&](std::istringstream& words) {
    std::uint32_t index = 0;
    Tick t;
    words >> index >> t.status;
    for (float& v : t.values) {
      std::string hex;
      words >> hex;
      v = std::bit_cast<float>(static_cast<std::uint32_t>(std::stoul(hex, nullptr, 16)));
    }
    if (!words || index != ticks.size()) {
      return false;
    }
    ticks.push_back(t);
    return true;
  });
}

bool read_tolerance(const char* path, std::map<std::string, double>& bounds) {
  bounds = auv::test::read_bounds<double>(path);
  for (const char* c : kChannels) {
    if (bounds.count(c) == 0) {
      return false;
    }
  }
  return true;
}

int compare(const std::vector<Tick>& host, const char* target_path, const char* tolerance_path) {
  std::vector<Tick> target;
  bool done = false;
  if (!read_target(target_path, target, done)) {
    std::fprintf(stderr, "error: cannot read the target's ACT lines from %s\n", target_path);
    return 1;
  }
  std::map<std::string, double> bounds;
  if (!read_tolerance(tolerance_path, bounds)) {
    std::fprintf(stderr, "error: %s must bound every channel\n", tolerance_path);
    return 1;
  }
  int status = 0;
  if (!done || target.size() != host.size()) {
    std::fprintf(stderr, "FAIL: the target replayed %zu of %zu ticks%s\n", target.size(),
                 host.size(), done ? "" : " and did not finish");
    status = 1;
  }
  const std::size_t n = std::min(target.size(), host.size());
  std::size_t identical = 0, status_mismatch = 0;
  for (std::size_t i = 0; i < n; ++i) {
    identical += std::memcmp(&host[i].values, &target[i].values, sizeof(host[i].values)) == 0;
    status_mismatch += host[i].status != target[i].status;
  }
  std::printf("replay: %zu ticks, %zu bit-identical, %zu with a different status\n", n, identical,
              status_mismatch);
  status = status_mismatch == 0 ? status : 1;
  for (std::size_t c = 0; c < kChannels.size(); ++c) {
    double worst = 0.0;
    std::size_t at = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const double d = std::fabs(static_cast<double>(host[i].values[c]) -
                                 static_cast<double>(target[i].values[c]));
      if (!(d <= worst)) {  // also catches NaN
        worst = d;
        at = i;
      }
    }
    const double bound = bounds[kChannels[c]];
    const bool ok = worst <= bound;
    std::printf("  %-10s max |host - target| = %.3g at tick %zu (bound %.3g): %s\n", kChannels[c],
                worst, at, bound, ok ? "ok" : "FAIL");
    status = ok ? status : 1;
  }
  return status;
}

}  // namespace

int main(int argc, char** argv) {
  return auv::test::replay_tool_main(argc, argv, "auv-nav-replay",
                                     "the replay configuration was refused", replay, compare);
}
