// `auv-sim compare-tracks`: distance between two mission runs at equal path progress.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace auv::sim::cli {

std::function<int()> add_compare_command(CLI::App& app);

}  // namespace auv::sim::cli
