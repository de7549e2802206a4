// A mission scenario: start pose, path, desired speed, current, duration. Loaded from a
// TOML file (host_sim/scenarios/*.toml, or a user's own); every mistake is reported with
// the file, the key and what is wrong.
#pragma once

#include <string>
#include <vector>

#include "firmware/core/guidance/guidance.hpp"
#include "firmware/core/guidance/guidance_defaults.hpp"
#include "firmware/core/guidance/path_segment.hpp"
#include "firmware/node/mission_monitor.hpp"
#include "host_sim/plant/ocean_current.hpp"
#include "host_sim/uncertainty/perturbations.hpp"

namespace auv::sim {

struct Scenario {
  std::string name;
  std::string description;
  std::string source;  ///< the file it came from
  double start_north_m = 0.0;
  double start_east_m = 0.0;
  double start_depth_m = 0.0;
  double start_heading_rad = 0.0;
  double start_surge_mps = 0.0;
  double surge_ref_mps = 1.8;
  double duration_s = 600.0;         ///< upper bound; the run ends earlier when the path is done
  double steady_from_s = 120.0;      ///< the `steady` metrics start here
  double settle_after_switch_s = 0;  ///< and leave out this long after each segment switch
  std::string propeller = "paper";   ///< "paper" (2450 rpm) or "stock" (1500 rpm)
  double lookahead_factor = 2.0;
  double corner_radius_m = 0.0;  ///< [guidance] corner_radius_m: corners rounded, 0 = not
  /// [guidance] turn_preview_s: the turn-rate feedforward's preview [s]
  double turn_preview_s = static_cast<double>(auv::core::guidance_defaults::kTurnPreview_s);
  core::guidance::GuidanceLaw guidance_law = core::guidance::GuidanceLaw::kLos;
  CurrentConfig current{};
  std::vector<core::guidance::PathSegment> path;
  // The uncertain bench (docs/uncertainty.md); all nominal unless the file says otherwise.
  ModelError model_error{};
  NavigationErrors navigation{};
  ActuatorErrors actuators{};
  /// The node's mission monitors ([supervision]; the node's defaults unless the file says
  /// otherwise; flown by the in-process node, docs/node.md "Supervision").
  node::MonitorLimits supervision{};
};

struct ScenarioResult {
  bool ok = false;
  std::string error;  ///< "<file>: <key>: <what is wrong>"
  Scenario scenario;
};

/// "los", "ilos", "alos": the guidance laws as scenarios, campaigns and the CLI name them.
[[nodiscard]] const char* guidance_law_name(core::guidance::GuidanceLaw law);
/// The law of a name; false for anything else.
[[nodiscard]] bool parse_guidance_law(const std::string& name, core::guidance::GuidanceLaw& law);

/// Loads a TOML scenario file.
ScenarioResult load_scenario_file(const std::string& path);

/// The same from TOML text; source_name stands for the file in errors and Scenario::source.
ScenarioResult load_scenario_text(const std::string& text, const std::string& source_name);

/// Resolves NAME (a file in the scenario directory) or a path to a .toml file.
ScenarioResult load_scenario(const std::string& name_or_file, const std::string& scenario_dir);

}  // namespace auv::sim
