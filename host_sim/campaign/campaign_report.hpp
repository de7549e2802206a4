// report.md and its PNG plots (gnuplot): the campaign's statistics as tables, the CDF of
// each metric per autopilot, each metric against the perturbations that move it most (by
// Spearman rank correlation), and the worst draws with the commands that replay them.
#pragma once

#include <string>

#include "host_sim/campaign/campaign_spec.hpp"
#include "host_sim/campaign/campaign_summary.hpp"
#include "host_sim/campaign/run_table.hpp"

namespace auv::sim::campaign {

/// Writes DIR/report.md (and DIR/plots/ when plots); returns "" or a warning (no gnuplot).
std::string write_report(const CampaignSpec& spec, const RunTable& table, const Summary& summary,
                         const std::string& out_dir, bool plots);

/// Spearman's rank correlation of x and y (average ranks for ties); 0 when either is constant.
double spearman(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace auv::sim::campaign
