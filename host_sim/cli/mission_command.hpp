// `auv-sim mission`: fly a scenario with the autopilot in the loop.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace auv::sim::cli {

std::function<int()> add_mission_command(CLI::App& app);

}  // namespace auv::sim::cli
