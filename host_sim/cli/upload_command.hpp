// `auv-sim upload`: a scenario's path as a mission to the node, read back and compared.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace auv::sim::cli {

std::function<int()> add_upload_command(CLI::App& app);

}  // namespace auv::sim::cli
