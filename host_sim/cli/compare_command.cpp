// `auv-sim compare-tracks`: prints the track difference as JSON.
#include "host_sim/cli/compare_command.hpp"

#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "host_sim/mission/track_compare.hpp"

namespace auv::sim::cli {
namespace {

struct Options {
  std::string a, b;
  double from_progress_m = 0.0;
};

std::string log_of(const std::string& path) {
  return std::filesystem::is_directory(path) ? (std::filesystem::path(path) / "log.csv").string()
                                             : path;
}

int run(const Options& o) {
  const TrackDifference d = compare_tracks(log_of(o.a), log_of(o.b), o.from_progress_m);
  if (!d.ok) {
    std::cerr << "auv-sim compare-tracks: " << d.error << "\n";
    return 2;
  }
  nlohmann::ordered_json j;
  j["a"] = o.a;
  j["b"] = o.b;
  j["from_progress_m"] = d.from_progress_m;
  j["to_progress_m"] = d.to_progress_m;
  j["samples"] = d.samples;
  j["horizontal_rms_m"] = d.horizontal_rms_m;
  j["horizontal_max_m"] = d.horizontal_max_m;
  j["depth_rms_m"] = d.depth_rms_m;
  j["depth_max_m"] = d.depth_max_m;
  std::cout << j.dump(2) << "\n";
  return 0;
}

}  // namespace

std::function<int()> add_compare_command(CLI::App& app) {
  auto options = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "compare-tracks",
      "Distance between the tracks of two mission runs at equal path progress (RMS and max, "
      "horizontal and depth), as JSON on stdout.");
  cmd->add_option("--a", options->a, "First run: its output directory or log.csv")->required();
  cmd->add_option("--b", options->b, "Second run: its output directory or log.csv")->required();
  cmd->add_option("--from-progress-m", options->from_progress_m,
                  "Compare from this path progress [m] on (default: all shared progress)")
      ->default_val(0.0);
  return [options]() { return run(*options); };
}

}  // namespace auv::sim::cli
