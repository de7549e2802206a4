// auv-node-replay: the host side of the node replay on the Cortex-M4F
// (tests/embedded/baremetal/node_replay_main.cpp). Runs a NavSample log through the node in
// lockstep on a loopback bus exactly as the target image does (tests/embedded/
// node_harness.hpp) and either prints the same NODE lines or compares them with the
// target's.
//
//   auv-node-replay <nav.bin>                                        print the host's lines
//   auv-node-replay <nav.bin> --compare <target.txt> --tolerance <t.txt>   compare, exit 0/1
//
// The tolerance file holds one line per ACT_COMMAND signal, "<signal> <bound in raw
// steps>". The node's mode must be the same on every tick.
#include <array>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "firmware/protocol/bits.hpp"
#include "firmware/protocol/codec.hpp"
#include "firmware/protocol/e2e.hpp"
#include "tests/embedded/host_replay/nav_log_file.hpp"
#include "tests/embedded/host_replay/replay_tool.hpp"
#include "tests/embedded/node_harness.hpp"
#include "tests/embedded/node_replay_line.hpp"

namespace p = auv::protocol;

namespace {

struct Tick {
  std::uint32_t mode = 0;
  std::array<std::uint8_t, 8> data{};
};

std::vector<Tick> replay(const std::vector<auv::core::NavSample>& samples, bool print) {
  // On the heap: the node and the bench side are 30 KB; the target holds them statically.
  const auto harness = std::make_unique<auv::test::NodeHarness>();
  std::vector<Tick> ticks;
  if (!harness->start(auv::node::NodeParameters{})) {
    return ticks;
  }
  for (std::size_t i = 0; i < samples.size(); ++i) {
    (void)harness->tick(samples[i]);
    const p::CanFrame& act = harness->last_act_frame();
    Tick t;
    t.mode = static_cast<std::uint32_t>(harness->node().mode());
    std::memcpy(t.data.data(), act.data.data(), t.data.size());
    ticks.push_back(t);
    if (print) {
      auv::baremetal::LineBuilder line;
      auv::test::format_node_line(line, static_cast<std::uint32_t>(i), harness->node().mode(), act);
      std::fputs(line.c_str(), stdout);
    }
  }
  return ticks;
}

// The target's NODE lines; `done` is set by its closing "DONE <n>" line.
bool read_target(const char* path, std::vector<Tick>& ticks, bool& done) {
  return auv::test::read_tagged_lines(path, "NODE", done, [&](std::istringstream& words) {
    std::uint32_t index = 0;
    Tick t;
    std::string hex;
    words >> index >> t.mode >> hex;
    if (!words || index != ticks.size() || hex.size() != 2 * t.data.size()) {
      return false;
    }
    for (std::size_t i = 0; i < t.data.size(); ++i) {
      t.data[i] = static_cast<std::uint8_t>(std::stoul(hex.substr(2 * i, 2), nullptr, 16));
    }
    ticks.push_back(t);
    return true;
  });
}

bool read_tolerance(const char* path, const p::Message& act,
                    std::map<std::string, long long>& bounds) {
  bounds = auv::test::read_bounds<long long>(path);
  for (const p::Signal& s : act.signals) {
    if (bounds.count(std::string(s.name)) == 0) {
      return false;
    }
  }
  return true;
}

/// The ACT_COMMAND frame of a tick.
p::CanFrame frame_of(const Tick& t) {
  const p::MessageLayout& act = p::layout_of<p::ActCommand>();
  p::CanFrame frame;
  frame.id = act.id;
  frame.dlc = act.dlc;
  std::memcpy(frame.data.data(), t.data.data(), t.data.size());
  return frame;
}

/// The raw steps of each ACT_COMMAND signal in a frame's data.
std::vector<long long> steps_of(const Tick& t) {
  const p::MessageLayout& act = p::layout_of<p::ActCommand>();
  const p::CanFrame frame = frame_of(t);
  p::RawFields fields{};
  p::unpack(act, frame, fields);
  std::vector<long long> steps;
  for (const p::SignalLayout& s : p::signals_of(act)) {
    const std::size_t i = steps.size();
    steps.push_back(s.kind == p::SignalKind::Signed ? p::bits::sign_extend(fields[i], s.length)
                                                    : static_cast<long long>(fields[i]));
  }
  return steps;
}

int compare(const std::vector<Tick>& host, const char* target_path, const char* tolerance_path) {
  const p::Message& act = p::spec_of<p::ActCommand>();
  std::vector<Tick> target;
  bool done = false;
  if (!read_target(target_path, target, done)) {
    std::fprintf(stderr, "error: cannot read the target's NODE lines from %s\n", target_path);
    return 1;
  }
  std::map<std::string, long long> bounds;
  if (!read_tolerance(tolerance_path, act, bounds)) {
    std::fprintf(stderr, "error: %s must bound every ACT_COMMAND signal\n", tolerance_path);
    return 1;
  }
  int status = 0;
  if (!done || target.size() != host.size()) {
    std::fprintf(stderr, "FAIL: the target replayed %zu of %zu ticks%s\n", target.size(),
                 host.size(), done ? "" : " and did not finish");
    status = 1;
  }
  const std::size_t n = std::min(target.size(), host.size());
  std::size_t identical = 0, mode_mismatch = 0, running = 0, counter_mismatch = 0, bad_crc = 0;
  const auto run_mode = static_cast<std::uint32_t>(p::NodeMode::Run);
  for (std::size_t i = 0; i < n; ++i) {
    identical += host[i].data == target[i].data ? 1u : 0u;
    mode_mismatch += host[i].mode != target[i].mode ? 1u : 0u;
    running += target[i].mode == run_mode ? 1u : 0u;
    const p::CanFrame frame = frame_of(target[i]);
    counter_mismatch +=
        p::e2e::counter_of(frame) != p::e2e::counter_of(frame_of(host[i])) ? 1u : 0u;
    bad_crc += p::e2e::compute_crc(frame) != frame.data[0] ? 1u : 0u;
  }
  std::printf(
      "node replay: %zu ticks, %zu ACT_COMMAND frames identical, %zu with a different mode, "
      "%zu with a different E2E counter, %zu with a bad CRC, %zu in RUN on the target\n",
      n, identical, mode_mismatch, counter_mismatch, bad_crc, running);
  status = mode_mismatch == 0 && counter_mismatch == 0 && bad_crc == 0 && running == n ? status : 1;
  std::vector<std::vector<long long>> host_steps, target_steps;
  for (std::size_t i = 0; i < n; ++i) {
    host_steps.push_back(steps_of(host[i]));
    target_steps.push_back(steps_of(target[i]));
  }
  for (std::size_t c = 0; c < act.signals.size(); ++c) {
    long long worst = 0;
    std::size_t at = 0;
    std::size_t differ = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const long long d = std::llabs(host_steps[i][c] - target_steps[i][c]);
      differ += d != 0 ? 1u : 0u;
      if (d > worst) {
        worst = d;
        at = i;
      }
    }
    const std::string name(act.signals[c].name);
    const bool ok = worst <= bounds[name];
    std::printf(
        "  %-16s max |host - target| = %lld steps at tick %zu, %zu ticks differ (bound %lld): %s\n",
        name.c_str(), worst, at, differ, bounds[name], ok ? "ok" : "FAIL");
    status = ok ? status : 1;
  }
  return status;
}

}  // namespace

int main(int argc, char** argv) {
  return auv::test::replay_tool_main(argc, argv, "auv-node-replay",
                                     "the node did not boot into RUN", replay, compare);
}
