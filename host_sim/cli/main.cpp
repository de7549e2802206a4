// auv-sim: the host test bench. Subcommands: maneuver (open loop), mission (closed loop),
// compare-tracks, report, campaign (Monte Carlo over the uncertain bench), upload (a
// mission to the node), rotate-key (the node's next bus key).
#include <CLI/CLI.hpp>
#include <iostream>
#include <string>

#include "host_sim/cli/campaign_command.hpp"
#include "host_sim/cli/compare_command.hpp"
#include "host_sim/cli/maneuver_command.hpp"
#include "host_sim/cli/mission_command.hpp"
#include "host_sim/cli/report_command.hpp"
#include "host_sim/cli/rotate_key_command.hpp"
#include "host_sim/cli/upload_command.hpp"

int main(int argc, char** argv) {
  CLI::App app{"auv-sim: 6-DOF NPS AUV II simulator and test bench for the AUV autopilot"};
  app.require_subcommand(1);
  const auto run_maneuver = auv::sim::cli::add_maneuver_command(app);
  const auto run_mission = auv::sim::cli::add_mission_command(app);
  const auto run_compare = auv::sim::cli::add_compare_command(app);
  const auto run_report = auv::sim::cli::add_report_command(app);
  const auto run_upload = auv::sim::cli::add_upload_command(app);
  const auto run_rotate_key = auv::sim::cli::add_rotate_key_command(app);
  std::string command_line;
  for (int i = 0; i < argc; ++i)
    command_line += (i == 0 ? "" : " ") + std::string(argv[i]);
  const auto run_campaign = auv::sim::cli::add_campaign_command(app, command_line);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);  // prints the message naming the problem
    return 2;
  }
  if (app.got_subcommand("maneuver")) {
    return run_maneuver();
  }
  if (app.got_subcommand("mission")) {
    return run_mission();
  }
  if (app.got_subcommand("compare-tracks")) {
    return run_compare();
  }
  if (app.got_subcommand("report")) {
    return run_report();
  }
  if (app.got_subcommand("upload")) {
    return run_upload();
  }
  if (app.got_subcommand("rotate-key")) {
    return run_rotate_key();
  }
  if (app.got_subcommand("campaign")) {
    return run_campaign();
  }
  return 2;
}
