// Cycle-time statistics of the tick, as F Prime's rate groups keep them: the last and the
// longest cycle, and the overruns (ticks that missed their deadline), for NODE_STATUS.
#pragma once

#include <cstdint>

#include "firmware/core/variant.hpp"
#include "hal/clock.hpp"

namespace auv::node::inline AUV_CORE_VARIANT {

struct CycleStats {
  std::uint32_t ticks = 0;
  std::uint32_t last_us = 0;  ///< duration of the last tick [us]
  std::uint32_t max_us = 0;   ///< longest tick since start [us]
  std::uint32_t overruns = 0;

  void record(hal::Micros cycle_us) {
    const std::uint32_t us =
        cycle_us <= 0
            ? 0u
            : (cycle_us >= 0xFFFFFFFF ? 0xFFFFFFFFu : static_cast<std::uint32_t>(cycle_us));
    ++ticks;
    last_us = us;
    if (us > max_us) {
      max_us = us;
    }
  }
  void add_overruns(std::uint32_t n) { overruns += n; }
};

}  // namespace auv::node::inline AUV_CORE_VARIANT
