// `auv-sim maneuver`: open-loop runs of the plant, written as CSV.
#pragma once

#include <CLI/CLI.hpp>

namespace auv::sim::cli {

/// Adds the subcommand; the returned callback runs it after parsing and gives the exit code.
std::function<int()> add_maneuver_command(CLI::App& app);

}  // namespace auv::sim::cli
