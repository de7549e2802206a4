// `auv-sim campaign`: Monte Carlo campaigns over the uncertain bench (run, merge, draw).
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <string>

namespace auv::sim::cli {

/// command_line: the whole invocation, for the manifest.
std::function<int()> add_campaign_command(CLI::App& app, const std::string& command_line);

}  // namespace auv::sim::cli
