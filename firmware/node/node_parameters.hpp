// The node's parameters: what CMD_PARAM may set, their ids and bounds. The autopilot's part
// is a core::AutopilotSetup, which core::make_autopilot_config turns into the configuration;
// the bench builds its in-process configuration from the same setup, so both sides fly the
// same thing.
//
// | id | name                       | values                           | default |
// |----|----------------------------|----------------------------------|---------|
// | 0  | controller                 | 0 adaptive (ann), 1 baseline     | 0       |
// | 1  | gains                      | 0 paper, 1 tuned                 | 1       |
// | 2  | surge_ref_mps              | (0, 3] [m/s]                     | 1.8     |
// | 3  | lookahead_factor           | [2, 5] (Delta = n L)             | 2       |
// | 4  | guidance_law               | 0 LOS, 1 integral LOS, 2 adaptive LOS | 0  |
// | 5  | propeller                  | 0 paper (2450 rpm), 1 stock (1500 rpm) | 0 |
// | 6  | failsafe_stern_rise_rad    | [0, 0.349] [rad] (20 deg fin limit) | 0.2618 (15 deg) |
// | 7  | corner_radius_m            | 0 (corners not rounded) or [10, 200] [m] | 0 |
// | 8  | turn_preview_s             | [0, 10] [s]                      | 2.5     |
// | 9  | monitor arm_tracking_after_s | [0, 86400] [s]               | 120     |
// | 10 | monitor cross_track_limit_m  | [0, 1000] [m], 0 off           | 25      |
// | 11 | monitor cross_track_time_s   | [0, 86400] [s], 0 off          | 60      |
// | 12 | monitor progress_window_s    | [0, 86400] [s], 0 off          | 60      |
// | 13 | monitor progress_min_m       | [0, 10000] [m], 0 off          | 10      |
// | 14 | monitor max_depth_m          | [0, 1000] [m], 0 off           | 120     |
// | 15 | monitor box_north_min_m      | [-1e6, 1e6] [m], mission coords | 0       |
// | 16 | monitor box_north_max_m      | [-1e6, 1e6] [m], mission coords | 0       |
// | 17 | monitor box_east_min_m       | [-1e6, 1e6] [m], mission coords | 0       |
// | 18 | monitor box_east_max_m       | [-1e6, 1e6] [m], mission coords | 0       |
// | 19 | monitor max_roll_rad         | [0, 3.1416] [rad], 0 off       | 0.6981  |
// | 20 | monitor max_pitch_rad        | [0, 3.1416] [rad], 0 off       | 0.6981  |
// | 21 | monitor mission_time_s       | [0, 604800] [s], 0 off         | 0       |
// | 22 | monitor navigation_lost_time_s | [0, 3600] [s], 0 off         | 10      |
//
// Choices are sent as 0.0 / 1.0 (/ 2.0); anything else is VALUE_OUT_OF_RANGE. The monitors'
// limits (mission_monitor.hpp) are parameters so that an operator, and the bench over a real
// bus, can set what a scenario's [supervision] says. Each is checked alone: the box is off
// while a minimum is not below its maximum, so one edge set before the other is not refused.
#pragma once

#include <cstdint>

#include "firmware/core/autopilot/ascent_setup.hpp"
#include "firmware/core/autopilot/autopilot_setup.hpp"
#include "firmware/protocol/enums.hpp"

// Outside variant.hpp's namespaces: the float and the fixed build of the node take the same
// configuration (plain floats and bytes), compiled once (auv_node_config).
namespace auv::node {

namespace param {
inline constexpr std::uint8_t kController = 0;
inline constexpr std::uint8_t kGains = 1;
inline constexpr std::uint8_t kSurgeRef = 2;
inline constexpr std::uint8_t kLookaheadFactor = 3;
inline constexpr std::uint8_t kGuidanceLaw = 4;
inline constexpr std::uint8_t kPropeller = 5;
inline constexpr std::uint8_t kFailsafeSternRise = 6;
inline constexpr std::uint8_t kCornerRadius = 7;
inline constexpr std::uint8_t kTurnPreview = 8;
inline constexpr std::uint8_t kArmTrackingAfter = 9;
inline constexpr std::uint8_t kCrossTrackLimit = 10;
inline constexpr std::uint8_t kCrossTrackTime = 11;
inline constexpr std::uint8_t kProgressWindow = 12;
inline constexpr std::uint8_t kProgressMin = 13;
inline constexpr std::uint8_t kMaxDepth = 14;
inline constexpr std::uint8_t kBoxNorthMin = 15;
inline constexpr std::uint8_t kBoxNorthMax = 16;
inline constexpr std::uint8_t kBoxEastMin = 17;
inline constexpr std::uint8_t kBoxEastMax = 18;
inline constexpr std::uint8_t kMaxRoll = 19;
inline constexpr std::uint8_t kMaxPitch = 20;
inline constexpr std::uint8_t kMissionTime = 21;
inline constexpr std::uint8_t kNavigationLostTime = 22;
inline constexpr std::uint8_t kCount = 23;
}  // namespace param

/// The reasons are the wire's (NODE_ABORT.reason, protocol/enums.hpp).
using AbortReason = protocol::AbortReason;

/// The mission monitors' limits (mission_monitor.hpp; parameters 9-22). A limit of 0 is off.
struct MonitorLimits {
  /// The tracking monitors (cross-track, progress) watch from this time on: the start of a
  /// run is a transient (the paper mission's vehicle starts at rest, 5 m off its helix, and
  /// is 34 m off after 36 s before it converges).
  float arm_tracking_after_s = 120.0f;
  float cross_track_limit_m = 25.0f;  ///< |e_y| above this ...
  float cross_track_time_s = 60.0f;   ///< ... for longer than this trips (0: off)
  float progress_window_s = 60.0f;    ///< over every window this long (0: off) ...
  float progress_min_m = 10.0f;       ///< ... the progress must grow at least this much
  float max_depth_m = 120.0f;         ///< deeper trips (0: off)
  float box_north_min_m = 0.0f;       ///< operating box; off while min >= max
  float box_north_max_m = 0.0f;
  float box_east_min_m = 0.0f;
  float box_east_max_m = 0.0f;
  float max_roll_rad = 0.6981f;          ///< 40 deg (0: off)
  float max_pitch_rad = 0.6981f;         ///< 40 deg (0: off)
  float mission_time_s = 0.0f;           ///< RUN longer than this trips (0: off)
  float navigation_lost_time_s = 10.0f;  ///< failsafe longer than this trips (0: off)
};

/// Empty when the limits are usable, else what is wrong (a static string).
[[nodiscard]] const char* validate(const MonitorLimits& limits);

struct NodeParameters {
  /// The autopilot's choices (parameters 0-5, 7, 8): the same type the simulator's scenario
  /// and the fixed-point core take (core/autopilot/autopilot_setup.hpp). Parameter 5 is
  /// stock_propellers (0 the paper's 2450 rpm, 1 the stock 1500 rpm); parameter 7,
  /// corner_radius_m, rounds the corners between two legs into arcs of this radius, 0 = flown
  /// as the paper does (core/guidance/corner_rounding.hpp).
  core::AutopilotSetup autopilot{};
  float failsafe_stern_rise_rad = 0.2618f;  ///< the failsafe puts the stern plane to -this
  /// The mission's supervision (parameters 9-22).
  MonitorLimits monitors{};
};

/// Sets one parameter. Accepted: it is set. UnknownId / ValueOutOfRange: nothing changes.
[[nodiscard]] protocol::AckResult set_parameter(NodeParameters& p, std::uint8_t id, float value);

/// The value of a parameter as CMD_ACK echoes it (0 for an unknown id).
[[nodiscard]] float parameter_value(const NodeParameters& p, std::uint8_t id);

/// The range of parameter 3 (the guidance's n, core/guidance/los.hpp: each build checks that
/// its core agrees).
inline constexpr float kLookaheadFactorMin = 2.0f;
inline constexpr float kLookaheadFactorMax = 5.0f;

/// CMD_PATH's ids of the paths a node can fly (path_store.hpp).
namespace path_id {
inline constexpr std::uint8_t kNone = 0;  ///< no path selected
inline constexpr std::uint8_t kPaperSpiral = 1;
inline constexpr std::uint8_t kUploaded = 255;
}  // namespace path_id

/// What the node boots with.
struct NodeConfig {
  NodeParameters parameters{};
  std::uint8_t path_id = path_id::kNone;  ///< selected at boot; kNone: wait for CMD_PATH
  core::AscentSetup ascent{};             ///< the way up after an abort (core/autopilot/ascent.hpp)
};

enum class [[nodiscard]] BootResult : std::uint8_t{
    kOk = 0,
    kBadConfiguration,  ///< the autopilot refused the parameters' configuration
    kUnknownPath,       ///< path_id is not in the store
    kBadSupervision,    ///< the monitor limits or the ascent configuration are unusable
};

}  // namespace auv::node
