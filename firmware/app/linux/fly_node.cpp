// auv-fw's node loop for one build of the node (fly_node.hpp): boots the node, runs the tick
// source until a stop or a limit, reports. Compiled twice: with the float core into auv-fw,
// and with AUV_CORE_FIXED (auv_fw_fly_fixed) for --core fixed, the Cortex-M3 image's node.
#include "firmware/app/linux/fly_node.hpp"

#include <csignal>
#include <cstdio>

#include "firmware/app/linux/latency_histogram.hpp"
#include "firmware/app/linux/loopback_stimulus.hpp"
#include "firmware/app/linux/realtime_setup.hpp"
#include "firmware/core/variant.hpp"
#include "firmware/node/node.hpp"
#include "firmware/node/tick_source.hpp"

namespace auv::app::AUV_CORE_VARIANT {
namespace {

const volatile std::sig_atomic_t* stop_ptr = nullptr;  ///< set by fly_node: main's signal flag

bool stopped() {
  return *stop_ptr != 0;
}

// Static storage: about 85 KB each, outside the stack, locked by mlockall with the rest.
LatencyHistogram g_cycle_us;
LatencyHistogram g_lateness_us;

const char* mode_name(protocol::NodeMode m) {
  switch (m) {
    case protocol::NodeMode::Boot:
      return "BOOT";
    case protocol::NodeMode::Idle:
      return "IDLE";
    case protocol::NodeMode::Run:
      return "RUN";
    case protocol::NodeMode::Abort:
      return "ABORT";
    case protocol::NodeMode::Failsafe:
      return "FAILSAFE";
  }
  return "?";
}

void print_histogram(const char* name, const LatencyHistogram& h) {
  std::printf("auv-fw: %s [us]: p50 %lld, p99 %lld, max %lld (%llu ticks)\n", name,
              static_cast<long long>(h.percentile_us(0.50)),
              static_cast<long long>(h.percentile_us(0.99)), static_cast<long long>(h.max_us()),
              static_cast<unsigned long long>(h.count()));
}

template <class N>
void print_report(const Options& o, const N& n, const hal::CanBus& bus) {
  const node::CycleStats& s = n.cycle_stats();
  std::printf("auv-fw: stopped after %u ticks (bus %s, tick %s); mode %s\n", s.ticks, o.bus,
              o.tick == TickMode::kSync ? "sync" : "realtime", mode_name(n.mode()));
  print_histogram("cycle time", g_cycle_us);
  if (o.tick == TickMode::kRealtime) {
    print_histogram("wake-up lateness", g_lateness_us);
  }
  std::printf("auv-fw: overruns %u\n", s.overruns);
  const protocol::RxCounters& rx = n.rx_counters();
  std::printf(
      "auv-fw: rx accepted %u, rejected %u (wrong dlc %u, bad crc %u, repeated %u, skipped %u, "
      "out of range %u, unknown id %u, unsealed %u, bad seal %u, tags tried %u)\n",
      rx.accepted, rx.rejected(), rx.wrong_dlc, rx.bad_crc, rx.repeated_counter, rx.skipped_counter,
      rx.out_of_range, rx.unknown_id, rx.unsealed, rx.bad_seal, rx.tags_tried);
  const node::MissionLinkCounters& m = n.mission_link().counters();
  std::printf(
      "auv-fw: mission transfer: messages %u, stored %u, refused %u, forged requests %u, stale "
      "requests %u, requests under another key %u, keys changed %u, key changes refused %u, "
      "transfers dropped %u, key id now %u\n",
      m.messages, m.missions_stored, m.missions_refused, m.requests_forged, m.requests_stale,
      m.requests_unknown_key, m.keys_changed, m.keys_refused, m.transfers_dropped,
      static_cast<unsigned>(n.key_id()));
  const hal::CanBusCounters& c = bus.counters();
  std::printf(
      "auv-fw: bus tx %u (later %u, errors %u, dropped %u), rx %u (errors %u, overflows %u), "
      "error frames %u, bus-off events %u%s\n",
      c.tx_frames, c.tx_later, c.tx_errors, n.frames_dropped(), c.rx_frames, c.rx_errors,
      c.rx_overflows, c.error_frames, c.bus_off_events, c.bus_off ? " (bus-off now)" : "");
}

struct Limits {
  std::uint32_t max_ticks;
  hal::Micros end_us;  ///< 0: none
  template <class N>
  [[nodiscard]] bool reached(const N& n, hal::Micros now_us) const {
    return (max_ticks != 0 && n.cycle_stats().ticks >= max_ticks) ||
           (end_us != 0 && now_us >= end_us);
  }
};

template <class N>
void run(const Options& o, N& n, hal::CanBus& bus, hal::Clock& clock, LoopbackStimulus* stimulus) {
  const Limits limits{
      o.max_ticks,
      o.duration_s > 0.0 ? clock.now_us() + static_cast<hal::Micros>(o.duration_s * 1e6) : 0};
  if (stimulus != nullptr) {
    stimulus->request_run();
  }
  if (o.tick == TickMode::kSync) {
    node::BasicSyncTickSource source(n, bus, clock);
    std::uint32_t tick = 0;
    while (!stopped() && !limits.reached(n, clock.now_us())) {
      if (stimulus != nullptr) {
        stimulus->send_navigation();
        stimulus->send_sync(tick++);
        stimulus->seal_navigation();
      }
      // Wait in short slices so a signal or the time limit is noticed.
      const node::SyncTick t = source.service(clock.now_us() + 200'000);
      if (t.ticked) {
        g_cycle_us.add(t.cycle_us);
      }
      if (stimulus != nullptr) {
        stimulus->drain();
      }
    }
    return;
  }
  node::BasicRealtimeTickSource source(n, bus, clock);
  source.start();
  while (!stopped() && !limits.reached(n, clock.now_us())) {
    if (stimulus != nullptr) {
      stimulus->send_navigation();
      stimulus->seal_navigation();
    }
    const node::RealtimeTick t = source.run_one();
    g_cycle_us.add(t.cycle_us);
    g_lateness_us.add(t.lateness_us);
    if (stimulus != nullptr) {
      stimulus->drain();
    }
  }
}

/// Boots the node, runs it until a stop, reports. The exit code.
template <class N>
int fly(const Options& options, N& n, hal::CanBus& bus, hal::Clock& clock,
        hal::LoopbackBus& loopback, const crypto::CmacKey& key) {
  const node::BootResult booted = n.boot(options.node);
  if (booted != node::BootResult::kOk) {
    std::fprintf(
        stderr, "auv-fw: the node did not boot: %s\n",
        booted == node::BootResult::kUnknownPath ? "unknown path id" : "configuration refused");
    return 1;
  }
  if (options.tick == TickMode::kRealtime) {
    print_realtime_setup(setup_realtime(options.priority));
  }
  if (!options.quiet) {
    std::printf(
        "auv-fw: node %s on %s, tick %s, core %s, controller %s, gains %s, path %u\n",
        mode_name(n.mode()), options.bus, options.tick == TickMode::kSync ? "sync" : "realtime",
        options.core == CoreBuild::kFixed ? "fixed" : "float",
        options.node.parameters.autopilot.controller == core::ControllerKind::kAdaptive ? "ann"
                                                                                        : "pid",
        options.node.parameters.autopilot.gains == core::GainPreset::kTuned ? "tuned" : "paper",
        static_cast<unsigned>(n.path()));
    std::fflush(stdout);
  }
  LoopbackStimulus stimulus(loopback.a(), key);
  run(options, n, bus, clock, is_loopback(options) ? &stimulus : nullptr);
  print_report(options, n, bus);
  return 0;
}

}  // namespace

int fly_node(const FlyContext& c) {
  stop_ptr = &c.stop;
  // static: the node is 28 KB, and lives as long as the process.
  static node::Node n(c.bus, c.clock, c.keys, c.freshness);
  return fly(c.options, n, c.bus, c.clock, c.loopback, c.keys.key());
}

}  // namespace auv::app::AUV_CORE_VARIANT
