// `auv-sim campaign [--spec FILE --out DIR ...] | merge | draw`.
#include "host_sim/cli/campaign_command.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "host_sim/campaign/campaign_draw.hpp"
#include "host_sim/campaign/campaign_runner.hpp"
#include "host_sim/campaign/campaign_spec.hpp"
#include "host_sim/io/atomic_file.hpp"

namespace auv::sim::cli {
namespace {

namespace c = campaign;

struct Options {
  std::string spec;
  std::string out;
  int jobs = 0;
  std::string shard = "0/1";
  bool resume = false;
  bool plots = true;
  bool quiet = false;
  bool check = false;
  std::vector<std::string> shard_dirs;  // merge
  int draw = -1;                        // draw
  std::string scenario;
  std::string autopilot;
  std::string command_line;
};

int fail(const std::string& message, int code) {
  std::cerr << "auv-sim campaign: " << message << "\n";
  return code;
}

bool read_text(const std::string& path, std::string& text) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    return false;
  std::ostringstream ss;
  ss << in.rdbuf();
  text = ss.str();
  return true;
}

int run(Options& o) {
  if (o.spec.empty())
    return fail("--spec FILE is required (or: campaign merge, campaign draw; see --help)", 2);
  if (o.check) {
    const c::SpecResult checked = c::load_campaign_spec(o.spec, AUV_SCENARIO_DIR);
    if (!checked.ok)
      return fail(checked.error, 2);
    if (!o.quiet)
      std::cout << o.spec << ": " << checked.spec.name << ", " << checked.spec.draws << " draws x "
                << checked.spec.scenarios.size() << " scenario(s) x "
                << checked.spec.autopilots.size()
                << " autopilot(s) = " << c::shard_runs(checked.spec, 0, 1).size() << " runs\n";
    return 0;
  }
  if (o.out.empty())
    return fail("--out DIR is required", 2);
  int k = -1, n = -1;
  char tail = 0;
  if (std::sscanf(o.shard.c_str(), "%d/%d%c", &k, &n, &tail) != 2 || n < 1 || k < 0 || k >= n)
    return fail("--shard must be K/N with 0 <= K < N (e.g. 3/8), not '" + o.shard + "'", 2);
  if (o.jobs < 0)
    return fail("--jobs must be >= 1", 2);
  std::string text;
  if (!read_text(o.spec, text))
    return fail(o.spec + ": cannot read the spec file", 2);
  const c::SpecResult loaded = c::load_campaign_spec(o.spec, AUV_SCENARIO_DIR);
  if (!loaded.ok)
    return fail(loaded.error, 2);
  if (k >= loaded.spec.draws)
    return fail("--shard " + o.shard + ": the campaign has only " +
                    std::to_string(loaded.spec.draws) + " draws, so shard " + std::to_string(k) +
                    " would be empty",
                2);
  c::RunnerOptions ro;
  ro.out_dir = o.out;
  ro.spec_text = text;
  ro.spec_dir = std::filesystem::absolute(o.spec).parent_path().string();
  ro.command_line = o.command_line;
  ro.jobs = o.jobs > 0 ? o.jobs : c::available_cpus();
  ro.shard_index = k;
  ro.shard_count = n;
  ro.resume = o.resume;
  ro.plots = o.plots;
  ro.quiet = o.quiet;
  if (!o.quiet) {
    std::cerr << "auv-sim campaign: " << loaded.spec.name << ", shard " << k << "/" << n << ": "
              << c::shard_runs(loaded.spec, k, n).size() << " runs on " << ro.jobs
              << " thread(s) -> " << o.out << "/\n";
  }
  const c::RunnerResult r = c::run_campaign(loaded.spec, ro);
  if (r.exit_code != 0)
    return fail(r.error, r.exit_code);
  if (!o.quiet && r.runs_flown > 0) {
    char line[200];
    std::snprintf(line, sizeof line,
                  "auv-sim campaign: %d runs flown in %.1f s (%.1f runs/s), %d resumed, %d not "
                  "ok -> %s/report.md\n",
                  r.runs_flown, r.seconds, r.seconds > 0 ? r.runs_flown / r.seconds : 0.0,
                  r.runs_resumed, r.runs_failed, o.out.c_str());
    std::cerr << line;
  }
  return 0;
}

int merge(Options& o) {
  const c::RunnerResult r =
      c::merge_campaign(o.shard_dirs, o.out, AUV_SCENARIO_DIR, o.command_line, o.plots);
  if (r.exit_code != 0)
    return fail(r.error, r.exit_code);
  if (!o.quiet)
    std::cerr << "auv-sim campaign merge: " << r.runs_total << " runs from " << o.shard_dirs.size()
              << " shards -> " << o.out << "/\n";
  return 0;
}

int draw(Options& o) {
  const c::SpecResult loaded = c::load_campaign_spec(o.spec, AUV_SCENARIO_DIR);
  if (!loaded.ok)
    return fail(loaded.error, 2);
  const c::CampaignSpec& spec = loaded.spec;
  if (o.draw < 0 || o.draw >= spec.draws)
    return fail("--draw must be in [0, " + std::to_string(spec.draws) + ")", 2);
  const Scenario* base = nullptr;
  std::string known;
  for (const Scenario& s : spec.scenarios) {
    known += " " + s.name;
    if (s.name == o.scenario || (o.scenario.empty() && spec.scenarios.size() == 1))
      base = &s;
  }
  if (base == nullptr)
    return fail(
        "--scenario: '" + o.scenario + "' is not a scenario of the spec (it has:" + known + ")", 2);
  const c::AutopilotSpec* autopilot = nullptr;
  known.clear();
  for (const c::AutopilotSpec& a : spec.autopilots) {
    known += " " + a.name;
    if (a.name == o.autopilot || (o.autopilot.empty() && a.name == spec.baseline))
      autopilot = &a;
  }
  if (autopilot == nullptr)
    return fail(
        "--autopilot: '" + o.autopilot + "' is not an autopilot of the spec (it has:" + known + ")",
        2);
  const std::string text = c::drawn_scenario_toml(spec, *base, *autopilot, o.draw);
  if (o.out.empty() || o.out == "-") {
    std::cout << text;
    return 0;
  }
  AtomicFile f(o.out);
  f.stream() << text;
  if (!f.commit())
    return fail("cannot write '" + o.out + "'", 2);
  if (!o.quiet)
    std::cerr << "auv-sim campaign draw: " << o.out << ": fly it with auv-sim mission --scenario "
              << o.out << " --controller " << autopilot->controller_name() << " --gains "
              << autopilot->gains_name() << " --out DIR\n";
  return 0;
}

}  // namespace

std::function<int()> add_campaign_command(CLI::App& app, const std::string& command_line) {
  auto options = std::make_shared<Options>();
  Options& o = *options;
  o.command_line = command_line;
  CLI::App* cmd = app.add_subcommand(
      "campaign",
      "Fly a Monte Carlo campaign over the uncertain bench: every draw of the spec's world "
      "(model error, navigation errors, currents, actuator faults, initial conditions) flown "
      "by every autopilot on every scenario, paired, with the node in this process over the "
      "loopback bus. Writes DIR/runs.csv (a row per run: status, metrics from the truth, the "
      "drawn values), DIR/summary.json (p50/p95/p99/max, completion, paired ratios and win "
      "rates; no times or paths), DIR/report.md with PNG plots, DIR/manifest.json (revision, "
      "times, rate). Exit 0 done, 2 bad input, 1 failure, 130 interrupted (--resume "
      "continues).");
  cmd->footer(std::string("\n") + c::spec_schema_text());
  cmd->add_option("--spec", o.spec, "Campaign spec (TOML; schema below and in docs/campaigns.md)");
  cmd->add_option("--out", o.out, "Output directory (created; must not hold another campaign)");
  cmd->add_option("--jobs", o.jobs,
                  "Worker threads (default: every CPU this process may use, e.g. a Slurm "
                  "task's allocation)");
  cmd->add_option("--shard", o.shard,
                  "Fly shard K of N (draws with index % N == K), K in 0..N-1; merge the shards "
                  "with `campaign merge`")
      ->default_val("0/1");
  cmd->add_flag("--check", o.check,
                "Only check the spec (and its scenarios): print what it would fly, exit 0, or "
                "the problem and exit 2");
  cmd->add_flag("--resume", o.resume,
                "Continue an interrupted campaign in --out (same spec and shard): fly only the "
                "runs missing from runs.partial.csv");
  cmd->add_flag("!--no-plots", o.plots, "Skip the PNG plots");
  cmd->add_flag("--quiet", o.quiet, "No progress");

  CLI::App* merge_cmd = cmd->add_subcommand(
      "merge",
      "Merge the finished shards of one campaign: runs.csv and summary.json equal those of "
      "the campaign flown unsharded, byte for byte");
  merge_cmd->add_option("--out", o.out, "Output directory for the merged campaign")->required();
  merge_cmd->add_option("shards", o.shard_dirs, "The shard folders (every K of one N)")->required();
  merge_cmd->add_flag("!--no-plots", o.plots, "Skip the PNG plots");
  merge_cmd->add_flag("--quiet", o.quiet, "No summary line");

  CLI::App* draw_cmd = cmd->add_subcommand(
      "draw",
      "Write one draw of a campaign as a scenario file: `auv-sim mission --scenario FILE` "
      "flies exactly that run again");
  draw_cmd->add_option("--spec", o.spec, "Campaign spec")->required();
  draw_cmd->add_option("--draw", o.draw, "Draw index")->required();
  draw_cmd->add_option("--scenario", o.scenario,
                       "Which of the spec's scenarios (default: the only one)");
  draw_cmd->add_option("--autopilot", o.autopilot,
                       "Which autopilot's guidance goes in the file (default: the baseline)");
  draw_cmd->add_option("--out", o.out, "Scenario file to write (default: stdout)");
  draw_cmd->add_flag("--quiet", o.quiet, "No hint line");

  return [options, merge_cmd, draw_cmd]() {
    if (merge_cmd->parsed())
      return merge(*options);
    if (draw_cmd->parsed())
      return draw(*options);
    return run(*options);
  };
}

}  // namespace auv::sim::cli
