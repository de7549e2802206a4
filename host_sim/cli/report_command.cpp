// `auv-sim report`: reads DIR/summary.json of each run and prints a Markdown table.
#include "host_sim/cli/report_command.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

namespace auv::sim::cli {
namespace {

struct Options {
  std::vector<std::string> runs;
  std::string block = "steady";
};

int run(const Options& o) {
  std::printf(
      "| controller | gains | current [m/s] | completed | cross-track RMS / max [m] | "
      "depth RMS / max [m] | speed RMS / max [m/s] | rudder sat. | stern sat. |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|\n");
  for (const std::string& dir : o.runs) {
    const std::filesystem::path file = std::filesystem::path(dir) / "summary.json";
    std::ifstream in(file);
    if (!in) {
      std::cerr << "auv-sim report: cannot read " << file.string() << "\n";
      return 2;
    }
    nlohmann::json j;
    try {
      in >> j;
      const auto& m = j.at(o.block);
      std::printf(
          "| %s | %s | %.2f | %s | %.3f / %.3f | %.3f / %.3f | %.3f / %.3f | %.1f %% | %.1f %% |\n",
          j.at("controller").get<std::string>().c_str(), j.at("gains").get<std::string>().c_str(),
          j.at("current_mps").get<double>(), j.at("completed").get<bool>() ? "yes" : "NO",
          m.at("cross_track_rms_m").get<double>(), m.at("cross_track_max_m").get<double>(),
          m.at("depth_rms_m").get<double>(), m.at("depth_max_m").get<double>(),
          m.at("speed_rms_mps").get<double>(), m.at("speed_max_mps").get<double>(),
          100.0 * m.at("rudder_saturated_fraction").get<double>(),
          100.0 * m.at("stern_saturated_fraction").get<double>());
    } catch (const nlohmann::json::exception& e) {
      std::cerr << "auv-sim report: " << file.string() << ": " << e.what() << "\n";
      return 2;
    }
  }
  return 0;
}

}  // namespace

std::function<int()> add_report_command(CLI::App& app) {
  auto options = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "report", "One Markdown table of the metrics in the summary.json of several mission runs.");
  cmd->add_option("runs", options->runs, "Output directories of mission runs")->required();
  cmd->add_option("--block", options->block, "Which metrics: steady (after convergence) or full")
      ->check(CLI::IsMember({"steady", "full"}))
      ->default_val("steady");
  return [options]() { return run(*options); };
}

}  // namespace auv::sim::cli
