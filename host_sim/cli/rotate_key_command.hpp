// `auv-sim rotate-key`: gives the node its next bus key, wrapped under the current one.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace auv::sim::cli {

std::function<int()> add_rotate_key_command(CLI::App& app);

}  // namespace auv::sim::cli
