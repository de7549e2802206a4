// auv-fw: the firmware node as a Linux process. Opens the bus (SocketCAN or the in-memory
// loopback with a stand-in vehicle), boots the node, runs the chosen tick source until a
// signal or a limit, and prints the cycle-time and bus statistics.
#include <csignal>
#include <cstdio>
#include <cstring>
#include <random>

#include "firmware/app/linux/fly_node.hpp"
#include "firmware/app/linux/options.hpp"
#include "firmware/node/node.hpp"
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

  const app::FlyContext context{options, *bus, clock, keys, freshness, loopback, g_stop};
  return options.core == app::CoreBuild::kFixed ? app::fx::fly_node(context)
                                                : app::fl::fly_node(context);
}
