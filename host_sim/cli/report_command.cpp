// `auv-sim report`: reads DIR/summary.json of each run and prints a Markdown table.
#include "host_sim/cli/report_command.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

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
      // A run that ended before the steady window has null metrics: shown as n/a.
      const auto pair = [&](const char* rms, const char* max) {
        if (m.at(rms).is_null())
          return std::string("n/a");
        char cell[64];
        std::snprintf(cell, sizeof cell, "%.3f / %.3f", m.at(rms).get<double>(),
                      m.at(max).get<double>());
        return std::string(cell);
      };
      const auto percent = [&](const char* key) {
        if (m.at(key).is_null())
          return std::string("n/a");
        char cell[32];
        std::snprintf(cell, sizeof cell, "%.1f %%", 100.0 * m.at(key).get<double>());
        return std::string(cell);
      };
      std::printf("| %s | %s | %.2f | %s | %s | %s | %s | %s | %s |\n",
                  j.at("controller").get<std::string>().c_str(),
                  j.at("gains").get<std::string>().c_str(), j.at("current_mps").get<double>(),
                  j.at("completed").get<bool>() ? "yes" : "NO",
                  pair("cross_track_rms_m", "cross_track_max_m").c_str(),
                  pair("depth_rms_m", "depth_max_m").c_str(),
                  pair("speed_rms_mps", "speed_max_mps").c_str(),
                  percent("rudder_saturated_fraction").c_str(),
                  percent("stern_saturated_fraction").c_str());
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
