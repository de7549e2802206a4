// Flies a campaign (or one shard of it) on all the cores it is given, and writes its
// outputs; merges shards. Files in DIR:
//   spec.toml          the spec as given (a resume and a merge check against it)
//   spec_dir           the spec's folder (absolute): relative scenario files resolve there
//   shard              "K/N"
//   runs.partial.csv   rows as they finish, one write per row: an interruption leaves whole
//                      rows only, and --resume flies what is missing
//   runs.csv, summary.json, report.md (+ plots/), manifest.json   when all runs are done
#pragma once

#include <string>
#include <vector>

#include "host_sim/campaign/campaign_spec.hpp"
#include "host_sim/campaign/run_table.hpp"

namespace auv::sim::campaign {

struct RunnerOptions {
  std::string out_dir;
  std::string spec_text;     ///< the spec file's bytes (copied to DIR/spec.toml)
  std::string spec_dir;      ///< the spec's folder: DIR/spec_dir, where a merge resolves files
  std::string command_line;  ///< for the manifest
  int jobs = 1;
  int shard_index = 0;
  int shard_count = 1;
  bool resume = false;
  bool plots = true;
  bool quiet = false;
};

struct RunnerResult {
  int exit_code = 0;  ///< 0 done, 1 failed, 2 bad input, 130 interrupted
  std::string error;
  int runs_total = 0;
  int runs_flown = 0;    ///< in this invocation
  int runs_resumed = 0;  ///< found done in runs.partial.csv
  int runs_failed = 0;   ///< status other than ok (incomplete included)
  double seconds = 0.0;  ///< wall time of the flying
};

/// The runs of a shard, in campaign order.
std::vector<RunKey> shard_runs(const CampaignSpec& spec, int shard_index, int shard_count);

/// Flies one run (the node in this process over the loopback bus).
FlownRun fly_run(const CampaignSpec& spec, const RunKey& key);

RunnerResult run_campaign(const CampaignSpec& spec, const RunnerOptions& options);

/// Merges shard folders into out_dir: equal to the unsharded campaign's runs.csv and
/// summary.json. The shards must hold the same spec and together every shard 0..N-1.
RunnerResult merge_campaign(const std::vector<std::string>& shard_dirs, const std::string& out_dir,
                            const std::string& scenario_dir, const std::string& command_line,
                            bool plots);

/// The number of CPUs this process may run on (a Slurm task's allocation, taskset).
int available_cpus();

}  // namespace auv::sim::campaign
