// Guidance: path -> desired course, heading reference and depth (paper Sec. 3.3.1).
//
// One update per control tick:
//   1. track the path (closest point, segment switching, helix turn continuity)
//   2. LOS / ILOS: chi_d = alpha + atan(-(e_y + sigma y_int) / Delta)          (eqs. 43-44)
//   3. course to heading: psi_d = chi_d - beta_hat, with beta_hat measured, beta = wrap(chi -
//      psi) over ground (LOS, ILOS), or estimated from the track errors (ALOS, which also
//      estimates the vertical crab angle alpha_hat for the depth laws; adaptive_los.hpp)
//   4. heading reference model: psi_d -> psi_ref, dpsi_ref/dt, d2psi_ref/dt2, fed forward
//      with the rate of psi_d that is known without differentiating noise: the turn rate
//      of the path tangent, kappa ds/dt, minus the rate of the crab estimate
//   5. depth: z_d(s), dz_d/dt = (dz_d/ds) ds/dt, e_z = z - z_d
// ds/dt is the rate of the closest point along the path: the ground velocity along the
// tangent, times R / rho on an arc (exactly the tangential velocity when on the circle).
// ALOS needs no velocity over ground: its ds/dt takes the speed through the water along
// the estimated course psi + beta_hat (the current along the path is left out, a few per
// cent of the feedforwards' size at 0.25 m/s).
// The path is copied in (fixed capacity), so the caller's storage need not outlive it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include "firmware/core/autopilot/autopilot_setup.hpp"
#include "firmware/core/complementary_filter.hpp"
#include "firmware/core/guidance/adaptive_los.hpp"
#include "firmware/core/guidance/crab_compensation.hpp"
#include "firmware/core/guidance/los.hpp"
#include "firmware/core/guidance/ned.hpp"
#include "firmware/core/guidance/path.hpp"
#include "firmware/core/guidance/path_segment.hpp"
#include "firmware/core/guidance/path_tracker.hpp"
#include "firmware/core/guidance/reference_model.hpp"
#include "firmware/core/real.hpp"

namespace auv::core::inline AUV_CORE_VARIANT::guidance {

inline constexpr std::size_t kMaxPathSegments = 64;

/// GuidanceConfig::heading_lead_s counts an arc whole up to this length [m], less from there,
/// linearly, and nothing from twice it: 10 s of travel at 1.8 m/s, about what the vehicle
/// takes to settle into a turn at full rudder (the yaw rate ~5 s, the sideslip longer). The
/// corners of waypoints-3d are 1.7-12.2 m of arc at 20 m; the lawnmower's half circles 78 m.
inline constexpr double kLeadArcFullM = 18.0;

/// GuidanceConfig::heading_lead_s counts an arc's turn from where its turn rate over ground
/// (ds/dt / R) passes this fraction of the heading reference's rate limit, and whole at the
/// limit. The lead makes up for the lag of a turn the rudder can barely give (saturated at
/// its start); a turn it gives easily has none to make up, and led it was cut: in a 0.3 m/s
/// head current (waypoints-3d, 1.5 m/s over ground on a 20 m arc, 0.075 rad/s) a 1.25 s lead
/// took the 25 deg corner 0.49 -> 1.23 m inside (docs/autopilot.md "Corners").
inline constexpr double kLeadRateFrom = 0.8;

/// The guidance law, as a mission chooses it: one type for both builds (autopilot_setup.hpp).
using GuidanceLaw = ::auv::core::GuidanceLaw;

struct GuidanceConfig {
  LosConfig los{};
  CrabConfig crab{};
  bool adaptive_los = false;  ///< ALOS (then not ILOS); the crab is not measured
  AdaptiveLosConfig alos{};
  ReferenceModelConfig heading_reference{};
  bool path_rate_feedforward = true;  ///< feed kappa ds/dt - dbeta_hat/dt to the model
  /// Navigation pre-filter (complementary_filter.hpp): north and east from themselves and
  /// the velocity over ground, crossover [rad/s], 0 = off (the paper's guidance). Not with
  /// ALOS, which assumes no velocity over ground.
  Real position_filter_rps = R(0);
  /// A measurement this far from the filtered position [m] > 0 is a fix, not noise (an INS
  /// reset, a surface GPS fix): the filter restarts at it instead of taking 1 / k to follow.
  Real position_filter_reset_m = R(5);
  /// |d2z_d/dt2| bound on the depth rate reference [m/s^2], 0 = none (the paper's). Where
  /// the vehicle's closest point enters a sloped path (or a segment's slope changes) dz_d/dt
  /// steps, and the diving law's command filters differentiate that step twice.
  Real depth_rate_slew_mps2 = R(0);
  /// Time constant [s] of a first-order low-pass after the slew, 0 = none. The slew alone
  /// leaves d2z_d/dt2 a step where the ramp starts and ends, and the diving law's third
  /// step acts on the third derivative: a one-tick stern kick of (slew / filter time
  /// constant), 2.5 m/s^3 at 0.05 m/s^2 and 0.02 s. After the low-pass the jerk is at most
  /// slew / depth_rate_smoothing_s.
  Real depth_rate_smoothing_s = R(0);
  /// Corners between two straight legs rounded into tangent arcs of this radius [m], 0 =
  /// none (the paper's: the vehicle switches leg at the waypoint). corner_rounding.hpp.
  Real corner_radius_m = R(0);
  /// The heading reference's turn-rate feedforward takes the path's curvature this far ahead
  /// [s of travel at the progress rate], 0 = at the closest point (the paper's).
  Real turn_preview_s = R(0);
  /// Where the turn eases ahead (the curvature there smaller in magnitude than here: an arc's
  /// end), the preview is this fraction of turn_preview_s, in [0, 1]. The vehicle needs more
  /// lead to build a yaw rate than to take one off: with the entry's 2.5 s at the exits too
  /// it straightened out early and left the lawnmower's half circles 0.4 m outside them
  /// (docs/autopilot.md "Corners").
  Real turn_preview_exit_fraction = R(0.8);
  /// The heading reference's target leads psi_d by the path's course change over this much
  /// travel ahead [s at the progress rate], counted on short arcs only (a corner's: whole up
  /// to kLeadArcFullM, none from twice that) whose turn rate nears the reference's limit
  /// (kLeadRateFrom), 0 = none (the paper's). An arc shorter than the vehicle's turn
  /// transient ends before the yaw rate and the sideslip have settled; where the rudder
  /// saturates, the ANN, which follows its reference closely, fell behind it and ran out of
  /// the turn (docs/autopilot.md "Corners"). On a long arc or a helix the lead would be a
  /// steady inward bias (0.83 m RMS of cross-track on the paper's helix at 1.25 s): there it
  /// is zero. Not with ALOS, whose ds/dt is through the water: the turn rate over ground that
  /// weighs the lead is not known there. At most pi/2 either way.
  Real heading_lead_s = R(0);
  /// The path's turn acceleration, kappa d(ds/dt)/dt (the ground speed along the path changes
  /// in a current as the path turns), fed forward to the heading reference through a
  /// first-order low-pass of this time constant [s] (ds/dt carries the INS's velocity noise),
  /// 0 = not fed (the paper's). With the turn rate alone the reference lags psi_d by that
  /// acceleration / omega^2: on the helix in the 0.25 m/s current ~0.002 rad once per turn,
  /// which the look-ahead turns into cross-track. The crab's own acceleration is left out:
  /// differentiated twice from the INS it saturated the ANN's rudder (docs/robustness.md).
  /// The curvature's steps are left to the rate feedforward (kappa changes, ds/dt does not).
  Real turn_accel_smoothing_s = R(0);
};

enum class GuidanceError : std::uint8_t {
  kOk = 0,
  kBadLosConfig,        ///< see validate(LosConfig)
  kBadCrabConfig,       ///< see validate(CrabConfig)
  kBadReferenceConfig,  ///< see validate(ReferenceModelConfig)
  kBadAlosConfig,       ///< see validate(AdaptiveLosConfig)
  kTwoLaws,             ///< ILOS and ALOS both enabled
  kBadPositionFilter,   ///< position_filter_rps < 0 or position_filter_reset_m <= 0
  kBadDepthRateSlew,    ///< depth_rate_slew_mps2 or depth_rate_smoothing_s < 0 or not finite
  kBadCornerRadius,     ///< corner_radius_m < 0 or not finite
  kBadTurnPreview,      ///< turn_preview_s or heading_lead_s < 0, exit fraction outside [0, 1],
                        ///< or not finite
  kBadTurnAccel,        ///< turn_accel_smoothing_s < 0 or not finite
  kEmptyPath,
  kPathTooLong,       ///< more than kMaxPathSegments
  kBadPathSegment,    ///< a segment fails validate(PathSegment)
  kCornerTooTight,    ///< a leg is shorter than its rounded corners' tangents
  kNotAContinuation,  ///< continue_path: the first segment is not the one being flown
};

[[nodiscard]] GuidanceError validate(const GuidanceConfig& config);

/// Switches `config` to `law` (ILOS's integral and ALOS on or off), the rest kept.
void use_law(GuidanceConfig& config, GuidanceLaw law);
[[nodiscard]] GuidanceLaw law_of(const GuidanceConfig& config);

enum class GuidanceStatus : std::uint8_t {
  kOk = 0,
  kNoPath,        ///< no path set: the output holds zeros, nothing advanced
  kInvalidInput,  ///< dt <= 0 or a non-finite input: previous output repeated
};

struct GuidanceInputs {
  NedPoint position;             ///< NED [m]
  Real heading_rad = R(0);       ///< psi, from north, clockwise positive
  Real yaw_rate_rps = R(0);      ///< r; only starts the reference model
  Real ground_north_mps = R(0);  ///< velocity over ground, north
  Real ground_east_mps = R(0);   ///< velocity over ground, east
  Real surge_mps = R(0);         ///< u through the water (ALOS's ds/dt)
  Real sway_mps = R(0);          ///< v through the water (ALOS's ds/dt)
};

struct GuidanceOutput {
  GuidanceStatus status = GuidanceStatus::kNoPath;

  Real path_course_rad = R(0);         ///< alpha (eq. 43)
  Real course_desired_rad = R(0);      ///< chi_d (eq. 44)
  Real heading_desired_rad = R(0);     ///< psi_d = chi_d - beta_hat, before the model
  Real heading_ref_rad = R(0);         ///< psi_ref, after the reference model
  Real heading_rate_ref_rps = R(0);    ///< dpsi_ref/dt
  Real heading_accel_ref_rps2 = R(0);  ///< d2psi_ref/dt2
  Real path_turn_rate_rps = R(0);      ///< kappa ds/dt, turn rate of the path tangent
  Real heading_rate_ff_rps = R(0);     ///< feedforward given to the model (0 when off)
  Real heading_lead_rad = R(0);        ///< added to psi_d for the model (heading_lead_s)

  Real course_rad = R(0);  ///< chi over ground
  Real ground_speed_mps = R(0);
  Real crab_rad = R(0);           ///< beta_hat
  Real crab_rate_rps = R(0);      ///< d(beta_hat)/dt
  Real vertical_crab_rad = R(0);  ///< alpha_hat (ALOS; else 0): pitch above the path's
  Real ilos_integral_m = R(0);    ///< y_int (0 without ILOS)

  Real cross_track_m = R(0);           ///< e_y, > 0 to starboard of the path
  Real vertical_track_m = R(0);        ///< e_z = z - z_d, > 0 below the path
  Real depth_desired_m = R(0);         ///< z_d(s)
  Real depth_rate_desired_mps = R(0);  ///< dz_d/dt
  Real progress_m = R(0);              ///< along the whole path
  Real progress_rate_mps = R(0);       ///< ds/dt
  NedPoint closest;                    ///< closest point on the current segment

  std::size_t segment_index = 0;
  bool segment_switched = false;  ///< in this update (the ILOS integral was reset)
  bool complete = false;          ///< the end of the path has been reached (sticky)
};

class Guidance {
 public:
  Guidance();

  /// Validates the whole configuration and applies all of it or none; resets the state.
  [[nodiscard]] GuidanceError configure(const GuidanceConfig& config);

  /// Copies the path in and restarts tracking from its first segment. What does not depend
  /// on the path (the heading and depth references, the crab, the position filter) goes on,
  /// so that a path can take another's place in flight. A refused path leaves the old one.
  [[nodiscard]] GuidanceError set_path(std::span<const PathSegment> segments);
  /// What set_path would answer, without touching anything.
  [[nodiscard]] GuidanceError check_path(std::span<const PathSegment> segments) const;
  template <std::size_t kCapacity>
  [[nodiscard]] GuidanceError set_path(const Path<kCapacity>& path) {
    return set_path(path.segments());
  }

  /// A window of a longer mission moves on (docs/protocol.md "Survey range"): `segments`
  /// take the path's place, and their first (after corner rounding) must be the segment
  /// being flown now, unchanged within 1 cm: tracking goes on along it without a restart
  /// (the arc history, ILOS and ALOS kept). The segments before it are dropped; their
  /// progress is returned in dropped_progress_m (the caller's progress offset grows by it).
  /// Refused (nothing changes): what set_path refuses, no path yet, kNotAContinuation.
  [[nodiscard]] GuidanceError continue_path(std::span<const PathSegment> segments,
                                            Real& dropped_progress_m);

  /// The navigation's origin moved by (north_m, east_m), whole metres: the path and every
  /// position held (the position filter, the last closest point) move by minus that, so that
  /// nothing downstream sees the move. Exact in both builds.
  void shift_origin(std::int32_t north_m, std::int32_t east_m);

  /// One guidance step of dt_s [s] > 0.
  GuidanceOutput update(const GuidanceInputs& inputs, Real dt_s);

  /// Back to the start of the path; ILOS, crab filter and reference model cleared (the
  /// reference model restarts from the measured heading on the next update).
  void reset();

  // State, for telemetry and tests.
  [[nodiscard]] const GuidanceConfig& config() const { return config_; }
  [[nodiscard]] std::span<const PathSegment> path() const { return path_.segments(); }
  [[nodiscard]] const PathTracker& tracker() const { return tracker_; }
  [[nodiscard]] const LosGuidance& los() const { return los_; }
  [[nodiscard]] const CrabEstimator& crab() const { return crab_; }
  [[nodiscard]] const AdaptiveLos& adaptive_los() const { return alos_; }
  [[nodiscard]] const HeadingReferenceModel& heading_reference() const { return reference_; }
  [[nodiscard]] bool reference_started() const { return reference_started_; }
  [[nodiscard]] const GuidanceOutput& last_output() const { return last_; }

 private:
  /// Copies a checked path in (check_path said kOk), its corners rounded.
  void load_path(std::span<const PathSegment> segments);
  /// The position the tracker reads: the measurement, or through the pre-filter.
  NedPoint filtered_position(const GuidanceInputs& inputs, Real dt_s);
  /// The path's curvature [1/m] where the turn-rate feedforward takes it (turn_preview_s).
  [[nodiscard]] Real curvature_ahead(const TrackResult& track, Real progress_rate_mps) const;
  /// kappa d(ds/dt)/dt, low-passed (GuidanceConfig::turn_accel_smoothing_s); 0 when off.
  Real smoothed_turn_accel(Real curvature_per_m, Real progress_rate_mps, Real cross_track_m,
                           Real dt_s);
  /// The path's curvature [1/m] preview_s of travel ahead of the closest point.
  [[nodiscard]] Real curvature_previewed(const TrackResult& track, Real preview_s,
                                         Real progress_rate_mps) const;
  /// The course change of the short arcs within heading_lead_s of travel ahead [rad].
  [[nodiscard]] Real heading_lead_rad(const TrackResult& track, Real progress_rate_mps) const;
  /// The length of the arc pieces before segment `index` that it continues (with those
  /// continue_path dropped before), at most 2 kLeadArcFullM; 0 for a line.
  [[nodiscard]] Real arc_run_before(std::size_t index) const;
  /// How much of an arc of radius_m's turn the lead counts at this progress rate, in [0, 1]
  /// (kLeadRateFrom).
  [[nodiscard]] Real hard_turn_weight(Real progress_rate_mps, Real radius_m) const;
  /// How much of arc `index` (length_m long)'s turn the lead counts, in [0, 1], from the
  /// length of the arc it is a piece of (the pieces that continue one another, as far as the
  /// path holds them).
  [[nodiscard]] Real short_arc_weight(std::size_t index, Real length_m) const;

  GuidanceConfig config_{};
  Path<kMaxPathSegments> path_{};
  PathTracker tracker_{};
  LosGuidance los_{};
  CrabEstimator crab_{};
  AdaptiveLos alos_{};
  Sideslip alos_sideslip_{};  ///< ALOS: beta_s
  ComplementaryFilter north_filter_{};
  ComplementaryFilter east_filter_{};
  Real last_ground_north_mps_ = R(0);  ///< for the filter's trapezoid
  Real last_ground_east_mps_ = R(0);
  bool position_filtered_ = false;     ///< the filters hold a position
  Real depth_rate_mps_ = R(0);         ///< the slewed depth rate reference of the last tick
  Real depth_rate_smooth_mps_ = R(0);  ///< the same after the low-pass
  bool depth_rate_started_ = false;
  /// kappa d(ds/dt)/dt after its low-pass (its steps, gain x input, are below Real's LSB).
  FineReal turn_accel_rps2_ = RF(0);
  Real last_progress_rate_mps_ = R(0);  ///< ds/dt of the last tick
  bool turn_accel_started_ = false;
  HeadingReferenceModel reference_{};
  bool reference_started_ = false;
  bool short_arcs_ = false;  ///< the path holds an arc the heading lead may count
  /// The length of the arc pieces that went on into the path's first segment and that
  /// continue_path dropped (as far as kLeadArcFullM needs to know), for short_arc_weight.
  Real arc_run_before_m_ = R(0);
  GuidanceOutput last_{};
};

}  // namespace auv::core::inline AUV_CORE_VARIANT::guidance
