// `auv-sim mission`: options, scenario, the run over CAN (the firmware node in this process,
// or auv-fw on a SocketCAN interface), log.csv, node.csv, path.csv, summary.json, plots.
#include "host_sim/cli/mission_command.hpp"

#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <numbers>

#include "host_sim/io/atomic_file.hpp"
#include "host_sim/mission/metrics.hpp"
#include "host_sim/mission/mission_output.hpp"
#include "host_sim/mission/mission_runner.hpp"
#include "host_sim/mission/scenario.hpp"

namespace auv::sim::cli {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

struct Options {
  std::string scenario;
  std::string controller = "ann";
  std::string gains = "tuned";
  double current_mps = 0.0;
  double current_dir_deg = 90.0;
  double duration_s = 0.0;
  std::string out;
  bool plots = true;
  bool quiet = false;
  std::string bus = "loopback";
  std::string key_path;
  std::string freshness_path;
  std::string tick = "sync";
  std::string core = "float";
  double nav_cut_at_s = -1.0;
  double nav_cut_for_s = 1.0;
  bool paper_conditions = false;
  double control_period_s = 0.01;
  double fin_limit_deg = 0.0;
  double start_surge_mps = 0.0;
  std::string guidance;
};

int fail(const std::string& message, int code) {
  std::cerr << "auv-sim mission: " << message << "\n";
  return code;
}

int run(Options& o, CLI::App& cmd) {
  ScenarioResult loaded = load_scenario(o.scenario, AUV_SCENARIO_DIR);
  if (!loaded.ok)
    return fail(loaded.error, 2);
  Scenario& sc = loaded.scenario;
  if (cmd.count("--current-mps") > 0) {
    if (!(o.current_mps >= 0.0 && std::isfinite(o.current_mps)))
      return fail("--current-mps must be >= 0", 2);
    sc.current.speed_mps = o.current_mps;
  }
  if (cmd.count("--current-dir-deg") > 0) {
    if (!std::isfinite(o.current_dir_deg))
      return fail("--current-dir-deg must be finite", 2);
    sc.current.direction_rad = o.current_dir_deg * kDeg;
  }
  if (!o.guidance.empty() && !parse_guidance_law(o.guidance, sc.guidance_law))
    return fail("--guidance must be los, ilos or alos, not \"" + o.guidance + "\"", 2);
  if (cmd.count("--duration-s") > 0) {
    if (!(o.duration_s > 0.0 && std::isfinite(o.duration_s)))
      return fail("--duration-s must be > 0", 2);
    sc.duration_s = o.duration_s;
  }
  if (cmd.count("--start-surge-mps") > 0) {
    if (!(o.start_surge_mps >= 0.0 && std::isfinite(o.start_surge_mps)))
      return fail("--start-surge-mps must be >= 0", 2);
    sc.start_surge_mps = o.start_surge_mps;
  }
  if (cmd.count("--nav-cut-at-s") > 0 && !(o.nav_cut_at_s >= 0.0 && std::isfinite(o.nav_cut_at_s)))
    return fail("--nav-cut-at-s must be >= 0", 2);
  if (!(o.nav_cut_for_s > 0.0 && std::isfinite(o.nav_cut_for_s)))
    return fail("--nav-cut-for-s must be > 0", 2);
  if (o.tick == "realtime" && o.bus == "loopback")
    return fail("--tick realtime needs --bus with a CAN interface (auv-fw on the other side)", 2);
  if (o.bus != "loopback" && (o.key_path.empty() || o.freshness_path.empty()))
    return fail("--bus " + o.bus + " needs --key FILE and --freshness FILE (docs/security.md)", 2);
  if (o.bus == "loopback" && (!o.key_path.empty() || !o.freshness_path.empty()))
    return fail(
        "--key and --freshness go with --bus IFACE (in this process a key is made for "
        "the run)",
        2);
  if (o.paper_conditions &&
      (o.core == "fixed" || o.bus != "loopback" || cmd.count("--nav-cut-at-s") > 0))
    return fail(
        "--paper-conditions flies the float core alone in this process: no --core fixed, no "
        "--bus, no --nav-cut-at-s",
        2);
  if ((cmd.count("--control-period-s") > 0 || cmd.count("--fin-limit-deg") > 0) &&
      !o.paper_conditions)
    return fail("--control-period-s and --fin-limit-deg go with --paper-conditions", 2);
  if (cmd.count("--fin-limit-deg") > 0 &&
      !(o.fin_limit_deg > 0.0 && std::isfinite(o.fin_limit_deg)))
    return fail("--fin-limit-deg must be > 0", 2);
  const double plant_steps = o.control_period_s / MissionOptions{}.step_s;
  if (!(plant_steps >= 1.0 - 1e-9 && std::fabs(plant_steps - std::round(plant_steps)) < 1e-9))
    return fail("--control-period-s must be a whole number (>= 1) of the plant's 0.01 s steps", 2);
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(o.out, ec);
  if (ec || !fs::is_directory(o.out))
    return fail("cannot create output directory '" + o.out + "'", 2);

  MissionOptions mo;
  mo.controller =
      o.controller == "pid" ? core::ControllerKind::kBaseline : core::ControllerKind::kAdaptive;
  mo.gains = o.gains == "paper" ? core::GainPreset::kPaper : core::GainPreset::kTuned;
  mo.bus = o.bus;
  mo.key_path = o.key_path;
  mo.freshness_path = o.freshness_path;
  mo.tick = o.tick == "realtime" ? TickSource::kRealtime : TickSource::kSync;
  mo.core = o.core == "fixed" ? CoreKind::kFixed : CoreKind::kFloat;
  mo.nav_cut_at_s = cmd.count("--nav-cut-at-s") > 0 ? o.nav_cut_at_s : -1.0;
  mo.nav_cut_for_s = o.nav_cut_for_s;
  mo.paper_conditions = o.paper_conditions;
  mo.paper_period_s = o.control_period_s;
  if (cmd.count("--fin-limit-deg") > 0)
    mo.paper_fin_limit_rad = o.fin_limit_deg * kDeg;
  const double period_s = o.paper_conditions ? o.control_period_s : 0.1;
  const int decimals = time_decimals(period_s);

  // Outputs of an earlier run in DIR must not survive to look like this run's.
  for (const char* f : {"log.csv", "node.csv", "summary.json", "path.csv"})
    fs::remove(fs::path(o.out) / f, ec);

  AtomicFile log((fs::path(o.out) / "log.csv").string());
  if (!log.ok())
    return fail("cannot write in '" + o.out + "'", 2);
  log.stream() << log_header();
  AtomicFile node_log((fs::path(o.out) / "node.csv").string());
  node_log.stream() << node_log_header();
  MetricsAccumulator steady(sc.steady_from_s, ErrorSource::kTruth, sc.settle_after_switch_s);
  MetricsAccumulator full(0.0);
  MetricsAccumulator belief(sc.steady_from_s, ErrorSource::kBelief, sc.settle_after_switch_s);
  ConvergenceTracker convergence;
  int next_progress_s = 60;
  const MissionResult result = run_mission(sc, mo, [&](const MissionTick& tick) {
    write_log_row(log.stream(), tick, decimals);
    write_node_row(node_log.stream(), tick, decimals);
    steady.add(tick);
    full.add(tick);
    belief.add(tick);
    convergence.add(tick);
    if (!o.quiet && tick.time_s >= next_progress_s) {
      std::cerr << "  t = " << next_progress_s << " s, progress "
                << static_cast<int>(tick.autopilot.telemetry.progress_m) << " m\r" << std::flush;
      next_progress_s += 60;
    }
  });
  if (!o.quiet)
    std::cerr << std::string(40, ' ') << "\r";
  // A run that broke off in flight (a non-finite plant, divergence) keeps its log and
  // summary, which show what happened; the exit code still says that it failed.
  const bool broke_off = result.configured && (result.nonfinite || result.diverged);
  if (!result.configured || (!result.error.empty() && !broke_off))
    return fail(result.error, 1);
  if (!log.commit())
    return fail("writing log.csv failed", 1);
  if (!node_log.commit())
    return fail("writing node.csv failed", 1);

  AtomicFile path_file((fs::path(o.out) / "path.csv").string());
  write_path_samples(path_file.stream(), sc.path, 0.5);
  if (!path_file.commit())
    return fail("writing path.csv failed", 1);

  RunSummary s;
  s.scenario = sc.name;
  s.controller = o.controller;
  s.gains = o.gains;
  s.core = o.core;
  s.core_source = o.bus == "loopback" ? "in process" : "as given to auv-fw (--core)";
  s.guidance = guidance_law_name(sc.guidance_law);
  s.current_mps = sc.current.speed_mps;
  s.current_dir_deg = sc.current.direction_rad / kDeg;
  s.duration_s = sc.duration_s;
  s.steady_from_s = sc.steady_from_s;
  s.period_s = period_s;
  s.paper_conditions = o.paper_conditions;
  s.paper_fin_limit_rad = mo.paper_fin_limit_rad;
  s.result = result;
  s.steady = steady.result();
  s.full = full.result();
  s.belief_steady = belief.result();
  s.convergence_bands = convergence.bands();
  s.convergence = convergence.result();
  s.world = sc;
  AtomicFile summary((fs::path(o.out) / "summary.json").string());
  write_summary_json(summary.stream(), s);
  if (!summary.commit())
    return fail("writing summary.json failed", 1);

  if (broke_off)
    return fail(result.error + " (log.csv and summary.json written to " + o.out + ")", 1);
  if (mo.nav_cut_at_s >= 0.0)
    std::cerr << "auv-sim mission: " << failsafe_report(mo, result) << "\n";
  if (result.aborted) {
    std::cerr << "auv-sim mission: the node aborted at t = " << result.aborted_at_s << " s ("
              << abort_reason_name(result.abort_reason) << ")";
    if (result.reached_surface_at_s >= 0.0)
      std::cerr << "; its ascent reached z < " << kSurfaceDepthM
                << " m at t = " << result.reached_surface_at_s
                << " s, where the run stops (the model has no free surface)";
    else
      std::cerr << "; its ascent did not reach the surface by the end of the run";
    std::cerr << "\n";
  }
  if (result.surfaced) {
    std::cerr << "auv-sim mission: warning: the vehicle rose above the surface (z < 0) at t = "
              << result.first_surfaced_time_s << " s; the model has no free surface\n";
  }
  if (o.plots) {
    const std::string problem =
        make_mission_plots(o.out, sc.name + " (" + o.controller + ", " + o.gains + ", current " +
                                      std::to_string(sc.current.speed_mps).substr(0, 4) + " m/s" +
                                      (o.paper_conditions ? ", paper conditions" : "") + ")");
    if (!problem.empty())
      std::cerr << "auv-sim mission: warning: " << problem << "\n";
  }
  if (!o.quiet) {
    std::cout << sc.name << " [" << o.controller << ", " << o.gains << ", "
              << guidance_law_name(sc.guidance_law)
              << (o.core == "fixed" ? (o.bus == "loopback" ? ", fixed-point core"
                                                           : ", fixed-point core (auv-fw's --core)")
                                    : "")
              << (o.paper_conditions ? ", paper conditions" : "") << ", current "
              << sc.current.speed_mps
              << " m/s]: " << (result.completed ? "completed" : "NOT completed")
              << " at t = " << result.end_time_s << " s; ";
    if (s.steady.samples == 0) {
      std::cout << "no steady samples (the run ended before t = " << sc.steady_from_s << " s)";
    } else {
      std::cout << "steady cross-track RMS " << s.steady.cross_track_rms_m << " m (p2p "
                << s.steady.cross_track_p2p_m << " m), depth RMS " << s.steady.depth_rms_m
                << " m, speed RMS " << s.steady.speed_rms_mps << " m/s, rudder saturated "
                << 100.0 * s.steady.rudder_saturated_fraction << " %";
    }
    std::cout << " -> " << o.out << "/\n";
  }
  return result.completed ? 0 : 3;
}

}  // namespace

std::function<int()> add_mission_command(CLI::App& app) {
  auto options = std::make_shared<Options>();
  Options& o = *options;
  CLI::App* cmd = app.add_subcommand(
      "mission",
      "Fly a scenario with the firmware node in the loop over CAN (10 Hz control, plant at "
      "100 Hz): in this process over an in-memory bus (default), or with auv-fw on a "
      "SocketCAN interface (--bus vcan0); or the core alone under the paper's own "
      "conditions (--paper-conditions). Writes DIR/log.csv (a row per tick: 10 Hz, 100 Hz "
      "under --paper-conditions; truth, references, "
      "errors, commands, telemetry: the same bytes either way), DIR/node.csv (the node's "
      "status per tick), DIR/path.csv, DIR/summary.json and PNG plots. Exit 0 when the path "
      "was completed, 3 when the time ran out first, 2 for bad input, 1 when the run failed "
      "(one that broke off in flight, non-finite or diverged, still writes log.csv and "
      "summary.json).");
  cmd->add_option("--scenario", o.scenario,
                  "Scenario name (a file in host_sim/scenarios, e.g. paper-spiral) or a path to "
                  "a .toml file")
      ->required();
  cmd->add_option("--controller", o.controller,
                  "ann: the paper's adaptive NN controllers; pid: the baseline")
      ->check(CLI::IsMember({"ann", "pid"}))
      ->default_val("ann");
  cmd->add_option("--gains", o.gains, "paper: the paper's gains; tuned: ours (docs/autopilot.md)")
      ->check(CLI::IsMember({"paper", "tuned"}))
      ->default_val("tuned");
  cmd->add_option("--guidance", o.guidance,
                  "los: LOS, the crab angle measured over ground; ilos: integral LOS; alos: "
                  "adaptive LOS, both crab angles estimated (overrides the scenario)")
      ->check(CLI::IsMember({"los", "ilos", "alos"}));
  cmd->add_option("--current-mps", o.current_mps,
                  "Ocean current speed [m/s] (overrides the scenario)");
  cmd->add_option(
      "--current-dir-deg", o.current_dir_deg,
      "Direction the current flows towards, from north [deg] (default: the scenario's)");
  cmd->add_option("--duration-s", o.duration_s,
                  "Longest simulated time [s] (overrides the scenario)");
  cmd->add_option("--out", o.out, "Output directory (created)")->required();
  cmd->add_option("--bus", o.bus,
                  "loopback: the firmware node in this process (default); or a SocketCAN "
                  "interface (vcan0, can0) with auv-fw running on it")
      ->default_val("loopback");
  cmd->add_option("--key", o.key_path,
                  "With --bus IFACE: the bus key file (32 hexadecimal digits, mode 0600), the one "
                  "auv-fw has (docs/security.md)");
  cmd->add_option("--freshness", o.freshness_path,
                  "With --bus IFACE: where this side's freshness values survive a restart "
                  "(created when missing; keep it between runs against the same auv-fw)");
  cmd->add_option("--tick", o.tick,
                  "sync: lockstep, a SYNC frame per tick, bit-reproducible (default); realtime: "
                  "the wall clock, auv-fw on its own 10 Hz clock (needs --bus IFACE)")
      ->check(CLI::IsMember({"sync", "realtime"}))
      ->default_val("sync");
  cmd->add_option("--core", o.core,
                  "The controller core behind the node. float: the vehicle build (default); "
                  "fixed: the node and the core in their fixed-point build (Q15.16, integer "
                  "only: the Cortex-M3 image's code, docs/fixed-point.md). On the loopback the "
                  "node in this process has it; with --bus IFACE "
                  "it is auv-fw's: start auv-fw with the same --core")
      ->check(CLI::IsMember({"float", "fixed"}))
      ->default_val("float");
  cmd->add_option("--nav-cut-at-s", o.nav_cut_at_s,
                  "Stop sending navigation at this time [s] (the node's watchdog must go to "
                  "failsafe; the simulator commands RUN 1 s after navigation is back)");
  cmd->add_option("--nav-cut-for-s", o.nav_cut_for_s, "Length of the navigation cut [s]")
      ->default_val(1.0);
  cmd->add_flag("--paper-conditions", o.paper_conditions,
                "The paper's own conditions: the float core alone in this process (no node, no "
                "bus, nothing quantised), stepped every --control-period-s, with ideal "
                "actuators (no saturation, no slew limit, no lag, in the plant and in the "
                "autopilot) and exact navigation (docs/autopilot.md)");
  cmd->add_option("--control-period-s", o.control_period_s,
                  "With --paper-conditions: the control period [s], a whole number of plant "
                  "steps of 0.01 s (default 0.01, the paper's step; 0.1 is the node's)")
      ->default_val(0.01);
  cmd->add_option("--fin-limit-deg", o.fin_limit_deg,
                  "With --paper-conditions: keep the fins within +-DEG (plant and autopilot), "
                  "ideal servos on real fins (default: no limit)");
  cmd->add_option("--start-surge-mps", o.start_surge_mps,
                  "Surge speed at the start [m/s] (overrides the scenario's)");
  cmd->add_flag("!--no-plots", o.plots, "Skip the PNG plots");
  cmd->add_flag("--quiet", o.quiet, "No progress or result line");
  return [options, cmd]() { return run(*options, *cmd); };
}

}  // namespace auv::sim::cli
