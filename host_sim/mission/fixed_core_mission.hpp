// The fixed-point core in the loop (`auv-sim mission --core fixed`, docs/fixed-point.md).
//
// The node is built on the float core, so the fixed-point core (core::FixedCoreAutopilot)
// takes the node's place in this process: it is stepped with the navigation the node would
// receive (the sample through the wire's quantisation, CanBridge::as_received), and what it
// outputs reaches the log as it would off the bus (ACT_COMMAND and the six TLM frames
// encoded as the node encodes them and decoded as the bridge does). So a fixed-point run and
// a float run of the same scenario differ in the core only, not in what the wire does. The
// node's modes, watchdog and failsafe are not part of this loop (core_mission.hpp):
// --core fixed flies the loopback, in lockstep, without a navigation cut.
#pragma once

#include <functional>

#include "firmware/core/autopilot/autopilot.hpp"
#include "host_sim/mission/core_mission.hpp"
#include "host_sim/mission/mission_runner.hpp"
#include "host_sim/mission/scenario.hpp"

namespace auv::sim {

/// Flies the scenario with the fixed-point core in the loop (MissionOptions::core == kFixed).
MissionResult run_fixed_core_mission(const Scenario& scenario, const MissionOptions& options,
                                     const std::function<void(const MissionTick&)>& on_tick);

}  // namespace auv::sim
