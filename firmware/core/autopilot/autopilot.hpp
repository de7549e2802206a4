// The autopilot step: NavSample -> ActuatorCommand + telemetry, once per control period.
//
//   guidance (path tracking, LOS eqs. 43-44, crab compensation, heading reference)
//     -> speed (Sec. 3.1) -> thrust -> propeller map -> rpm
//     -> diving (Sec. 3.2) -> stern plane
//     -> steering (Sec. 3.3.2) -> rudder
//   -> amplitude and slew limits (CommandShaper)
// or the baseline PID/PI laws in place of the three adaptive ones. Pure: no I/O, no
// clock; the node calls step() at 10 Hz.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include "firmware/core/autopilot/actuator_command.hpp"
#include "firmware/core/autopilot/autopilot_config.hpp"
#include "firmware/core/autopilot/command_shaper.hpp"
#include "firmware/core/autopilot/nav_sample.hpp"
#include "firmware/core/guidance/guidance.hpp"
#include "firmware/core/guidance/path_segment.hpp"

namespace auv::core::inline AUV_CORE_VARIANT {

enum class [[nodiscard]] AutopilotError : std::uint8_t{
    kOk = 0,
    kBadPeriod,
    kBadSpeedRef,
    kBadGuidance,
    kBadSpeedController,
    kBadDivingController,
    kBadSteeringController,
    kBadBaseline,
    kBadPropellers,
    kBadPath,
    kThrustAboveMap,  ///< a speed law may ask for more thrust than the propellers give
    kNotConfigured,   ///< set_path before a successful configure
};

enum class AutopilotStatus : std::uint8_t {
  kOk = 0,
  kNotReady,      ///< not configured or no path: neutral command
  kInvalidInput,  ///< invalid or non-finite navigation: previous command held
  kComplete,      ///< the end of the path was reached; still steering along its end
};

/// One tick's telemetry: path errors, references, adaptive state, saturation.
struct AutopilotTelemetry {
  Real cross_track_m = R(0);
  Real vertical_track_m = R(0);   ///< z - z_d
  Real speed_error_mps = R(0);    ///< u - u_d
  Real heading_error_rad = R(0);  ///< psi - psi_ref (wrapped)
  Real course_desired_rad = R(0);
  Real heading_desired_rad = R(0);
  Real heading_ref_rad = R(0);
  Real heading_rate_ref_rps = R(0);
  Real depth_desired_m = R(0);
  Real depth_rate_desired_mps = R(0);
  Real surge_ref_mps = R(0);
  Real crab_rad = R(0);
  Real progress_m = R(0);
  Real thrust_n = R(0);
  Real speed_weight_norm = R(0);
  Real diving_w1_norm = R(0);
  Real diving_w2_norm = R(0);
  Real steering_weight_norm = R(0);
  Real steering_b_hat = R(0);
  Real pitch_command_rad = R(0);
  bool rudder_saturated = false;  ///< at the amplitude limit (the law's or the shaper's)
  bool stern_saturated = false;
  bool thrust_saturated = false;
  bool complete = false;
  std::uint8_t segment_index = 0;
};

struct AutopilotOutput {
  ActuatorCommand command;
  AutopilotTelemetry telemetry;
  AutopilotStatus status = AutopilotStatus::kNotReady;
};

class Autopilot {
 public:
  Autopilot() = default;

  /// Applies a whole valid configuration (and resets) or nothing.
  AutopilotError configure(const AutopilotConfig& config);
  /// Sets the path to follow and resets.
  AutopilotError set_path(std::span<const guidance::PathSegment> segments);
  /// In flight: the path takes the place of the one being followed, tracked from its first
  /// segment; the laws, their adaptive states and the guidance's references go on (no
  /// reset). A refused path leaves the old one in place.
  AutopilotError switch_path(std::span<const guidance::PathSegment> segments);
  /// A window of a longer mission moves on (Guidance::continue_path): nothing restarts; the
  /// progress of the segments dropped is returned in dropped_progress_m.
  AutopilotError continue_path(std::span<const guidance::PathSegment> segments,
                               Real& dropped_progress_m);
  /// The navigation's origin moved by whole metres (Guidance::shift_origin): the samples
  /// from now on are relative to the new one. Before any path: nothing to move.
  void shift_origin(std::int32_t north_m, std::int32_t east_m);
  /// What set_path or switch_path would answer about the path (configured, path valid).
  [[nodiscard]] AutopilotError check_path(std::span<const guidance::PathSegment> segments) const;
  /// The surge speed to fly [m/s] > 0, without a reset (a mission's own speed in flight).
  AutopilotError set_surge_ref(Real surge_ref_mps);

  /// One control period. The command is held when the sample is invalid.
  AutopilotOutput step(const NavSample& nav);

  /// Adaptive states, filters and guidance back to their start; the slew limits go on
  /// from the last command sent (so a reset or a new path in flight does not step the
  /// actuators).
  void reset();
  /// The same, with the slew limits restarting from `current` (e.g. the failsafe command
  /// the node has been sending).
  void reset(const ActuatorCommand& current);

  [[nodiscard]] const AutopilotConfig& config() const { return config_; }
  [[nodiscard]] const guidance::Guidance& guidance() const { return guidance_; }
  /// The guidance's segment index of its last output (0 right after a new path): what the
  /// node reads of either build (FixedCoreAutopilot has the same).
  [[nodiscard]] std::size_t guidance_segment_index() const {
    return guidance_.last_output().segment_index;
  }
  [[nodiscard]] const control::SpeedController& speed() const { return speed_; }
  [[nodiscard]] const control::DivingController& diving() const { return diving_; }
  [[nodiscard]] const control::SteeringController& steering() const { return steering_; }
  [[nodiscard]] bool ready() const { return configured_ && has_path_; }

 private:
  struct LawOutput {
    Real thrust_n;
    Real stern_rad;
    Real rudder_rad;
  };
  LawOutput run_adaptive(const NavSample& nav, const guidance::GuidanceOutput& g,
                         AutopilotTelemetry& t);
  LawOutput run_baseline(const NavSample& nav, const guidance::GuidanceOutput& g,
                         AutopilotTelemetry& t);

  AutopilotConfig config_{};
  guidance::Guidance guidance_{};
  control::SpeedController speed_{};
  control::DivingController diving_{};
  control::SteeringController steering_{};
  control::BaselineSpeed baseline_speed_{};
  control::BaselineDepth baseline_depth_{};
  control::BaselineHeading baseline_heading_{};
  control::PropellerMap propellers_{};
  CommandShaper shaper_{};
  AutopilotOutput last_{};
  bool configured_ = false;
  bool has_path_ = false;
};

}  // namespace auv::core::inline AUV_CORE_VARIANT
