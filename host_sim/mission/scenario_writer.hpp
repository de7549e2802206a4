// A scenario back to TOML, every value exact (doubles with 17 digits, the path's floats with
// 9): loading the file gives the same scenario, so a campaign's draw can be flown again alone.
#pragma once

#include <ostream>

#include "host_sim/mission/scenario.hpp"

namespace auv::sim {

void write_scenario_toml(std::ostream& os, const Scenario& s);

}  // namespace auv::sim
