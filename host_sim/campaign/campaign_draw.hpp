// One draw of a campaign's world: (spec seed, draw index) gives exactly one set of values,
// from the bench's own keyed random numbers (keyed_random.hpp), whatever the shard, the
// thread or the order. A draw becomes a scenario file (the base scenario with the drawn world
// in its tables); the campaign flies that file's parse, so writing it out replays the run.
#pragma once

#include <string>

#include "host_sim/campaign/campaign_spec.hpp"
#include "host_sim/mission/scenario.hpp"

namespace auv::sim::campaign {

/// The base scenario with draw `index`'s world, the autopilot's guidance and a description
/// that says where it came from.
[[nodiscard]] Scenario drawn_scenario(const CampaignSpec& spec, const Scenario& base,
                                      const AutopilotSpec& autopilot, int index);

/// The same as TOML text (exact: loading it gives the scenario that flies).
[[nodiscard]] std::string drawn_scenario_toml(const CampaignSpec& spec, const Scenario& base,
                                              const AutopilotSpec& autopilot, int index);

}  // namespace auv::sim::campaign
