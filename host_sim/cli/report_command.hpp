// `auv-sim report`: one table of the steady metrics of several mission runs.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace auv::sim::cli {

std::function<int()> add_report_command(CLI::App& app);

}  // namespace auv::sim::cli
