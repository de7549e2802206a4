// `auv-sim maneuver`: options, validation, the run, the CSV.
#include "host_sim/cli/maneuver_command.hpp"

#include <cstdio>
#include <iostream>
#include <memory>

#include "host_sim/io/atomic_file.hpp"
#include "host_sim/maneuver/maneuver.hpp"

namespace auv::sim::cli {
namespace {

struct Options {
  ManeuverSpec spec;
  double until_s = -1.0;
  double zigzag_deg = 0.0;
  double current_dir_deg = 0.0;
  std::string propeller = "paper";
  std::string out;
};

void write_row(std::ostream& os, const PlantState& s, bool surfaced) {
  char line[512];
  const auto& nu = s.nu;
  const auto& eta = s.eta;
  std::snprintf(
      line, sizeof line,
      "%.1f,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%d\n",
      s.time_s, nu(0), nu(1), nu(2), nu(3), nu(4), nu(5), eta(0), eta(1), eta(2), eta(3), eta(4),
      eta(5), s.act.rudder_rad, s.act.stern_rad, s.act.rpm_port, s.act.rpm_stbd, surfaced ? 1 : 0);
  os << line;
}

int run(Options& o, CLI::App& cmd) {
  ManeuverSpec& spec = o.spec;
  if (cmd.count("--until-s") > 0)
    spec.until_s = o.until_s;
  if (cmd.count("--zigzag-deg") > 0)
    spec.zigzag_deg = o.zigzag_deg;
  spec.current.direction_rad = o.current_dir_deg * kDegToRad;
  spec.prop_limit_rpm = o.propeller == "stock" ? kStockPropLimitRpm : kPaperPropLimitRpm;
  if (const std::string problem = validate(spec); !problem.empty()) {
    std::cerr << "auv-sim maneuver: " << problem << "\n";
    return 2;
  }
  AtomicFile file(o.out);
  if (!file.ok()) {
    std::cerr << "auv-sim maneuver: cannot write '" << o.out
              << "' (does its directory exist and is it writable?)\n";
    return 2;
  }
  file.stream() << "t,u,v,w,p,q,r,x,y,z,phi,theta,psi,delta_r,delta_s,n_port,n_stbd,surfaced\n";
  const ManeuverResult result = run_maneuver(
      spec, [&](const PlantState& s, bool surfaced) { write_row(file.stream(), s, surfaced); });
  if (!result.finite) {
    std::cerr << "auv-sim maneuver: the state became non-finite after " << result.samples
              << " samples; no output written\n";
    return 1;
  }
  if (!file.commit()) {
    std::cerr << "auv-sim maneuver: writing '" << o.out << "' failed\n";
    return 1;
  }
  if (result.surfaced) {
    std::cerr << "auv-sim maneuver: warning: the vehicle rose above the surface (z < 0) at t = "
              << result.first_surfaced_time_s
              << " s; the model has no free surface, so what follows is not physical "
                 "(column 'surfaced' = 1)\n";
  }
  std::cout << "wrote " << o.out << " (" << result.samples << " samples at 10 Hz)\n";
  return 0;
}

}  // namespace

std::function<int()> add_maneuver_command(CLI::App& app) {
  auto options = std::make_shared<Options>();
  Options& o = *options;
  CLI::App* cmd = app.add_subcommand(
      "maneuver",
      "Open-loop run of the 6-DOF plant: both propellers at --rpm, fins held between --from-s "
      "and --until-s (or a zigzag). The vehicle starts at rest at the origin, heading north. "
      "Writes a CSV at 10 Hz: t,u,v,w,p,q,r,x,y,z,phi,theta,psi,delta_r,delta_s,n_port,n_stbd "
      "(SI units, radians) and a 'surfaced' flag (1 once the vehicle has been above z = 0).");
  cmd->add_option("--rpm", o.spec.rpm, "Propeller speed of both shafts [rpm]")->required();
  cmd->add_option("--rudder-deg", o.spec.rudder_deg,
                  "Rudder [deg]; positive turns the vehicle to port")
      ->default_val(0.0);
  cmd->add_option("--stern-deg", o.spec.stern_deg,
                  "Stern plane [deg]; positive pitches the nose down (dives)")
      ->default_val(0.0);
  cmd->add_option("--from-s", o.spec.from_s, "Fins take their values from T0 [s]")
      ->default_val(0.0);
  cmd->add_option("--until-s", o.until_s, "... until T1 [s] (default: the end)");
  cmd->add_option("--zigzag-deg", o.zigzag_deg,
                  "Zigzag: rudder +-A deg, switched each time the heading departs A deg from "
                  "the initial heading");
  cmd->add_option("--current-mps", o.spec.current.speed_mps, "Ocean current speed [m/s]")
      ->default_val(0.0);
  cmd->add_option("--current-dir-deg", o.current_dir_deg,
                  "Direction the current flows towards, from north, clockwise [deg]")
      ->default_val(0.0);
  cmd->add_option("--depth-m", o.spec.depth_m, "Initial depth Z0 [m]")->default_val(10.0);
  cmd->add_option("--duration-s", o.spec.duration_s, "Simulated time [s]")->required();
  cmd->add_option("--propeller", o.propeller,
                  "Propeller limit: 'paper' = 2450 rpm (3.08 m/s top speed), 'stock' = 1500 rpm "
                  "(the published NPS AUV II)")
      ->check(CLI::IsMember({"paper", "stock"}))
      ->default_val("paper");
  cmd->add_option("--step-s", o.spec.step_s, "RK4 step [s]; must divide 0.1 s")->default_val(0.01);
  cmd->add_option("--out", o.out, "Output CSV file")->required();
  return [options, cmd]() { return run(*options, *cmd); };
}

}  // namespace auv::sim::cli
