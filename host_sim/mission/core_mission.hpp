// A controller core flown in the node's place: the mission loop without the node and
// without a bus. Each tick the world's navigation goes straight into the core's step and
// its output straight to the actuators, nothing quantised; the node's modes, watchdog and
// failsafe are not in this loop (no navigation cut). The paper's own conditions fly it
// (paper_conditions.hpp): the float core at the paper's 0.01 s step with ideal actuators.
// (Both builds of the core fly behind the node otherwise: the node in either build, node.hpp.)
#pragma once

#include <functional>
#include <optional>

#include "firmware/core/autopilot/autopilot.hpp"
#include "firmware/node/mission_window.hpp"
#include "host_sim/mission/mission_runner.hpp"
#include "host_sim/mission/scenario.hpp"
#include "host_sim/plant/actuators.hpp"

namespace auv::sim {

/// How the core is flown.
struct CoreLoop {
  double period_s = 0.1;  ///< the control period: the core steps once per tick
  /// The plant's actuators in place of the scenario's (ideal_actuator_limits()).
  std::optional<ActuatorLimits> actuators;
};

/// One control period of the core: navigation in (north and east from the grid origin),
/// command and telemetry out (progress, completion and segment in the mission's terms).
using CoreStep =
    std::function<core::AutopilotOutput(const core::NavSample&, node::GridOrigin origin)>;

/// Flies the scenario with `step` in the loop until the core says the path is complete or
/// the scenario's duration; `on_tick` sees every tick. The result is `configured`.
MissionResult run_core_mission(const Scenario& scenario, const MissionOptions& options,
                               const CoreLoop& loop, const CoreStep& step,
                               const std::function<void(const MissionTick&)>& on_tick);

}  // namespace auv::sim
