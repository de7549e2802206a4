// A scenario's uncertain world (start, current, model error, navigation and actuator
// errors) as JSON, in the scenario file's units: for summary.json and the campaign.
#pragma once

#include <nlohmann/json.hpp>

#include "host_sim/mission/scenario.hpp"

namespace auv::sim {

[[nodiscard]] nlohmann::ordered_json world_json(const Scenario& s);

}  // namespace auv::sim
