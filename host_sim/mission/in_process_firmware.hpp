// The firmware node in the simulator's process, behind the simulator's end of a loopback
// bus. To the simulator it is just a CAN bus (hal::CanBus); whenever the simulator waits
// for frames, the node first handles what was sent to it (lockstep: a SYNC runs its tick),
// so one thread plays both sides deterministically, through the same codec as over vcan.
// The node runs in either build: the float one (node::Node), or its fixed-point build, the
// Cortex-M3 image's code (fixed_node_host.hpp).
#pragma once

#include <memory>
#include <optional>
#include <span>

#include "firmware/node/node.hpp"
#include "firmware/node/tick_source.hpp"
#include "hal/linux/linux_clock.hpp"
#include "hal/loopback/loopback_bus.hpp"
#include "hal/loopback/ram_freshness_store.hpp"
#include "hal/loopback/ram_key_store.hpp"
#include "host_sim/mission/fixed_node_host.hpp"

namespace auv::sim {

/// Which build of the controller core flies (docs/fixed-point.md).
enum class CoreKind {
  kFloat,  ///< the vehicle build
  kFixed,  ///< the node's and the core's fixed-point build (Q15.16), the Cortex-M3 image's
};

/// A bus key for a run whose both ends are in this process (from std::random_device).
[[nodiscard]] crypto::Aes128Key random_bus_key();

class InProcessFirmware final : public hal::CanBus {
 public:
  /// Boots the node with its defaults (IDLE, no path): the simulator configures it over
  /// the bus, as it would auv-fw. `key` is the bus key the simulator shares (a key made for
  /// the run: random_bus_key()); the node's freshness lives in RAM, as under QEMU.
  InProcessFirmware(CoreKind core, const crypto::Aes128Key& key);
  /// Boots with this configuration (the defaults when it is refused: check the mode).
  InProcessFirmware(const node::NodeConfig& config, CoreKind core, const crypto::Aes128Key& key);
  /// Boots with the node's freshness in `node_store`, which outlives this: a node that
  /// reboots onto what it stored (a vehicle's flash page, auv-fw's --freshness file).
  InProcessFirmware(CoreKind core, const crypto::Aes128Key& key, hal::FreshnessStore& node_store);
  InProcessFirmware(const InProcessFirmware&) = delete;
  InProcessFirmware& operator=(const InProcessFirmware&) = delete;

  hal::IoStatus send(const hal::CanFrame& frame) override;
  /// Runs the node on what it was sent, then hands out the next frame it answered with.
  /// Never waits: kLater means the node has nothing more to say.
  hal::IoStatus receive(hal::CanFrame& frame, hal::Micros deadline_us) override;
  hal::IoStatus set_filters(std::span<const hal::CanFilter> filters) override;
  [[nodiscard]] const hal::CanBusCounters& counters() const override { return bus_.a().counters(); }

  [[nodiscard]] CoreKind core() const { return core_; }
  /// The node on the float core (CoreKind::kFloat only), for tests that look inside it.
  [[nodiscard]] const node::Node& node() const;
  /// The receive checker's counters, of either node.
  [[nodiscard]] const protocol::RxCounters& rx_counters() const;

 private:
  void start(const node::NodeConfig& config);
  void run_node();

  hal::LoopbackBus bus_{};
  hal::LinuxClock clock_{};  ///< real time, for the node's cycle-time statistics only
  hal::RamKeyStore key_store_{};
  protocol::KeyRing keys_;
  hal::RamFreshnessStore freshness_{};
  hal::FreshnessStore& node_store_;  ///< freshness_ unless the caller gave one
  CoreKind core_;
  std::optional<node::Node> float_node_;
  std::optional<node::SyncTickSource> float_source_;
  std::unique_ptr<FixedNodeHost> fixed_node_;
};

}  // namespace auv::sim
