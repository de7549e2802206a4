// auv-fw: the firmware node as a Linux process. Opens the bus (SocketCAN or the in-memory
// loopback with a stand-in vehicle), boots the node, runs the chosen tick source until a
// signal or a limit, and prints the cycle-time and bus statistics.
#include <csignal>
#include <cstdio>
#include <cstring>
#include <random>

#include "firmware/app/linux/latency_histogram.hpp"
#include "firmware/app/linux/loopback_stimulus.hpp"
#include "firmware/app/linux/options.hpp"
#include "firmware/app/linux/realtime_setup.hpp"
#include "firmware/node/node.hpp"
#include "firmware/node/node_fixed_core.hpp"
#include "firmware/node/tick_source.hpp"
#include "hal/linux/file_freshness_store.hpp"
#include "hal/linux/key_file.hpp"
#include "hal/linux/linux_clock.hpp"
#include "hal/linux/socketcan_bus.hpp"
#include "hal/loopback/loopback_bus.hpp"
#include "hal/loopback/ram_freshness_store.hpp"
#include "hal/loopback/ram_key_store.hpp"

namespace {

using namespace auv;

volatile std::sig_atomic_t g_stop = 0;

void on_signal(int /*signal*/) {
  g_stop = 1;
}

/// SIGINT/SIGTERM end the loop; no SA_RESTART, so a waiting ppoll returns at once.
void install_signal_handlers() {
  struct sigaction action {};
  action.sa_handler = on_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = 0;
  (void)sigaction(SIGINT, &action, nullptr);
  (void)sigaction(SIGTERM, &action, nullptr);
}

// Static storage: about 85 KB each, outside the stack, locked by mlockall with the rest.
app::LatencyHistogram g_cycle_us;
app::LatencyHistogram g_lateness_us;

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

void print_histogram(const char* name, const app::LatencyHistogram& h) {
  std::printf("auv-fw: %s [us]: p50 %lld, p99 %lld, max %lld (%llu ticks)\n", name,
              static_cast<long long>(h.percentile_us(0.50)),
              static_cast<long long>(h.percentile_us(0.99)), static_cast<long long>(h.max_us()),
              static_cast<unsigned long long>(h.count()));
}

template <class N>
void print_report(const app::Options& o, const N& n, const hal::CanBus& bus) {
  const node::CycleStats& s = n.cycle_stats();
  std::printf("auv-fw: stopped after %u ticks (bus %s, tick %s); mode %s\n", s.ticks, o.bus,
              o.tick == app::TickMode::kSync ? "sync" : "realtime", mode_name(n.mode()));
  print_histogram("cycle time", g_cycle_us);
  if (o.tick == app::TickMode::kRealtime) {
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
void run(const app::Options& o, N& n, hal::CanBus& bus, hal::Clock& clock,
         app::LoopbackStimulus* stimulus) {
  const Limits limits{
      o.max_ticks,
      o.duration_s > 0.0 ? clock.now_us() + static_cast<hal::Micros>(o.duration_s * 1e6) : 0};
  if (stimulus != nullptr) {
    stimulus->request_run();
  }
  if (o.tick == app::TickMode::kSync) {
    node::BasicSyncTickSource source(n, bus, clock);
    std::uint32_t tick = 0;
    while (g_stop == 0 && !limits.reached(n, clock.now_us())) {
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
  while (g_stop == 0 && !limits.reached(n, clock.now_us())) {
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
int fly(const app::Options& options, N& n, hal::CanBus& bus, hal::Clock& clock,
        hal::LoopbackBus& loopback, const crypto::CmacKey& key) {
  const node::BootResult booted = n.boot(options.node);
  if (booted != node::BootResult::kOk) {
    std::fprintf(
        stderr, "auv-fw: the node did not boot: %s\n",
        booted == node::BootResult::kUnknownPath ? "unknown path id" : "configuration refused");
    return 1;
  }
  if (options.tick == app::TickMode::kRealtime) {
    app::print_realtime_setup(app::setup_realtime(options.priority));
  }
  if (!options.quiet) {
    std::printf(
        "auv-fw: node %s on %s, tick %s, core %s, controller %s, gains %s, path %u\n",
        mode_name(n.mode()), options.bus,
        options.tick == app::TickMode::kSync ? "sync" : "realtime",
        options.core == app::CoreBuild::kFixed ? "fixed" : "float",
        options.node.parameters.autopilot.controller == core::ControllerKind::kAdaptive ? "ann"
                                                                                        : "pid",
        options.node.parameters.autopilot.gains == core::GainPreset::kTuned ? "tuned" : "paper",
        static_cast<unsigned>(n.path()));
    std::fflush(stdout);
  }
  app::LoopbackStimulus stimulus(loopback.a(), key);
  run(options, n, bus, clock, app::is_loopback(options) ? &stimulus : nullptr);
  print_report(options, n, bus);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  app::Options options;
  const app::ParseResult parsed = app::parse_options(argc, argv, options);
  if (!parsed.ok) {
    std::fprintf(stderr, "auv-fw: %s\n", parsed.message);
    return 2;
  }
  if (options.help) {
    app::print_usage();
    return 0;
  }
  install_signal_handlers();

  // The bus key and the freshness store first (before any hardware): from files on a CAN
  // interface; on the loopback,
  // where the stand-in vehicle is in this process, a key made for the run and RAM.
  crypto::Aes128Key key_bytes{};
  std::uint8_t key_id = 0;
  if (app::is_loopback(options)) {
    std::random_device random;
    for (std::uint8_t& b : key_bytes) {
      b = static_cast<std::uint8_t>(random());
    }
  } else {
    const hal::KeyFileResult loaded = hal::load_key_file(options.key_path);
    if (loaded.status != hal::KeyFileStatus::kOk) {
      std::fprintf(stderr, "auv-fw: --key %s: %s\n", options.key_path,
                   hal::describe(loaded.status));
      return 1;
    }
    key_bytes = loaded.key;
    key_id = loaded.id;
  }
  // A rotated key replaces the key file (on the loopback: RAM, the run's key is its own).
  static hal::RamKeyStore ram_keys;
  static hal::KeyFileStore file_keys(app::is_loopback(options) ? "" : options.key_path);
  static protocol::KeyRing keys(
      key_bytes, key_id,
      app::is_loopback(options) ? static_cast<hal::KeyStore&>(ram_keys) : file_keys);
  key_bytes.fill(0);
  static hal::RamFreshnessStore ram_freshness;
  static hal::FileFreshnessStore file_freshness(app::is_loopback(options) ? ""
                                                                          : options.freshness_path);
  if (!app::is_loopback(options)) {
    std::uint64_t probe = 0;
    const hal::FreshnessStatus status = file_freshness.load(0, probe);
    if (!file_freshness.usable() ||
        (status != hal::FreshnessStatus::kOk && status != hal::FreshnessStatus::kMissing)) {
      std::fprintf(stderr,
                   "auv-fw: --freshness %s: the freshness file cannot be used (%s); the node "
                   "would not know which values it has sent\n",
                   options.freshness_path,
                   status == hal::FreshnessStatus::kCorrupt ? "it fails its checks" : "I/O error");
      return 1;
    }
  }
  hal::FreshnessStore& freshness =
      app::is_loopback(options) ? static_cast<hal::FreshnessStore&>(ram_freshness) : file_freshness;

  hal::LinuxClock clock;
  hal::LoopbackBus loopback;
  hal::SocketCanBus socketcan;
  hal::CanBus* bus = &loopback.b();
  if (!app::is_loopback(options)) {
    const hal::SocketCanBus::OpenResult opened = socketcan.open(options.bus);
    if (!opened.ok()) {
      std::fprintf(stderr, "auv-fw: cannot open CAN interface '%s': %s (%s)\n", options.bus,
                   hal::SocketCanBus::describe(opened.error), std::strerror(opened.errno_value));
      return 1;
    }
    bus = &socketcan;
  }
  if (bus->set_filters(node::kNodeFilters) != hal::IoStatus::kOk) {
    std::fprintf(stderr, "auv-fw: the bus refused the node's receive filters\n");
    return 1;
  }

  // static: the node is 28 KB, and lives as long as the process.
  if (options.core == app::CoreBuild::kFixed) {
    static node::FixedCoreNode n(*bus, clock, keys, freshness);
    return fly(options, n, *bus, clock, loopback, keys.key());
  }
  static node::Node n(*bus, clock, keys, freshness);
  return fly(options, n, *bus, clock, loopback, keys.key());
}
