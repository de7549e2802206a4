// A node in this process and an operator's credentials for it (a key made for the run,
// freshness in RAM, a manual clock: the node answers at once): what `auv-sim upload` and
// `auv-sim rotate-key` use for --bus loopback.
#pragma once

#include "hal/loopback/manual_clock.hpp"
#include "hal/loopback/ram_freshness_store.hpp"
#include "host_sim/mission/in_process_firmware.hpp"
#include "host_sim/mission/mission_upload.hpp"

namespace auv::sim {

struct InProcessOperator {
  crypto::Aes128Key key_bytes = random_bus_key();
  InProcessFirmware firmware{CoreKind::kFloat, key_bytes};
  crypto::CmacKey key{key_bytes};
  hal::RamFreshnessStore freshness{};
  hal::ManualClock clock{1'000'000};

  [[nodiscard]] BusCredentials credentials() { return {key, freshness, 0}; }
};

}  // namespace auv::sim
