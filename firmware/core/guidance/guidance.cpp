// Guidance: tracking, LOS / ILOS, crab compensation, heading reference and depth.
#include "firmware/core/guidance/guidance.hpp"

#include "firmware/contract/contract.hpp"
#include "firmware/core/guidance/corner_rounding.hpp"
#include "firmware/core/math.hpp"

namespace auv::core::inline AUV_CORE_VARIANT::guidance {

namespace m = auv::core::math;

namespace {

/// The heading lead's arcs: whole up to kLeadArcFullM, nothing from twice it.
constexpr Real kLeadArcFull = R(kLeadArcFullM);
constexpr Real kLeadArcNone = R(2 * kLeadArcFullM);

bool finite(const GuidanceInputs& in) {
  return m::all_finite({in.position.north_m, in.position.east_m, in.position.down_m, in.heading_rad,
                        in.yaw_rate_rps, in.ground_north_mps, in.ground_east_mps, in.surge_mps,
                        in.sway_mps});
}

}  // namespace

GuidanceError validate(const GuidanceConfig& config) {
  if (validate(config.los) != LosConfigError::kOk) {
    return GuidanceError::kBadLosConfig;
  }
  if (validate(config.crab) != CrabConfigError::kOk) {
    return GuidanceError::kBadCrabConfig;
  }
  if (validate(config.heading_reference) != ReferenceModelConfigError::kOk) {
    return GuidanceError::kBadReferenceConfig;
  }
  if (validate(config.alos) != AdaptiveLosConfigError::kOk) {
    return GuidanceError::kBadAlosConfig;
  }
  if (config.adaptive_los && config.los.integral_enabled) {
    return GuidanceError::kTwoLaws;
  }
  if (!m::is_finite(config.depth_rate_slew_mps2) || config.depth_rate_slew_mps2 < R(0) ||
      !m::is_finite(config.depth_rate_smoothing_s) || config.depth_rate_smoothing_s < R(0)) {
    return GuidanceError::kBadDepthRateSlew;
  }
  if (!m::is_finite(config.corner_radius_m) || config.corner_radius_m < R(0)) {
    return GuidanceError::kBadCornerRadius;
  }
  if (!m::is_finite(config.turn_preview_s) || config.turn_preview_s < R(0) ||
      !m::is_finite(config.heading_lead_s) || config.heading_lead_s < R(0) ||
      !(config.turn_preview_exit_fraction >= R(0) && config.turn_preview_exit_fraction <= R(1))) {
    return GuidanceError::kBadTurnPreview;
  }
  if (!m::is_finite(config.turn_accel_smoothing_s) || config.turn_accel_smoothing_s < R(0)) {
    return GuidanceError::kBadTurnAccel;
  }
  if (!m::is_finite(config.position_filter_rps) || config.position_filter_rps < R(0) ||
      !m::is_finite(config.position_filter_reset_m) || !(config.position_filter_reset_m > R(0))) {
    return GuidanceError::kBadPositionFilter;
  }
  return GuidanceError::kOk;
}

void use_law(GuidanceConfig& config, GuidanceLaw law) {
  config.los.integral_enabled = law == GuidanceLaw::kIlos;
  config.adaptive_los = law == GuidanceLaw::kAlos;
}

GuidanceLaw law_of(const GuidanceConfig& config) {
  if (config.adaptive_los) {
    return GuidanceLaw::kAlos;
  }
  return config.los.integral_enabled ? GuidanceLaw::kIlos : GuidanceLaw::kLos;
}

Guidance::Guidance() {
  // The default configuration is valid; applying it derives Delta and the bounds.
  (void)configure(GuidanceConfig{});
}

GuidanceError Guidance::configure(const GuidanceConfig& config) {
  const GuidanceError error = validate(config);
  if (error != GuidanceError::kOk) {
    return error;
  }
  config_ = config;
  // Each part was validated above, so none of these can refuse.
  const LosConfigError los = los_.configure(config.los);
  const CrabConfigError crab = crab_.configure(config.crab);
  const AdaptiveLosConfigError alos = alos_.configure(config.alos);
  const ReferenceModelConfigError reference = reference_.configure(config.heading_reference);
  AUV_EXPECTS(los == LosConfigError::kOk && crab == CrabConfigError::kOk &&
              alos == AdaptiveLosConfigError::kOk && reference == ReferenceModelConfigError::kOk);
  reset();
  return GuidanceError::kOk;
}

void Guidance::load_path(std::span<const PathSegment> segments) {
  path_.clear();
  if (config_.corner_radius_m > R(0)) {
    const CornerResult rounded = round_corners(segments, config_.corner_radius_m, path_);
    AUV_EXPECTS(rounded.error == CornerError::kOk);  // checked above: cannot refuse
  } else {
    for (const PathSegment& segment : segments) {
      const PathError added = path_.add(segment);
      AUV_EXPECTS(added == PathError::kOk);  // validated and within capacity: cannot refuse
    }
  }
  // Whether the heading lead can be anything but zero here: a helix or a lawnmower's half
  // circles need not walk the path ahead every tick.
  short_arcs_ = false;
  for (const PathSegment& segment : path_.segments()) {
    short_arcs_ = short_arcs_ ||
                  (segment.kind == SegmentKind::kArc && segment_length_m(segment) < kLeadArcNone);
  }
}

GuidanceError Guidance::set_path(std::span<const PathSegment> segments) {
  if (const GuidanceError error = check_path(segments); error != GuidanceError::kOk) {
    return error;
  }
  load_path(segments);
  arc_run_before_m_ = R(0);
  tracker_.reset();
  los_.reset();
  alos_.reset();
  last_ = GuidanceOutput{};
  return GuidanceError::kOk;
}

GuidanceError Guidance::continue_path(std::span<const PathSegment> segments,
                                      Real& dropped_progress_m) {
  if (const GuidanceError error = check_path(segments); error != GuidanceError::kOk) {
    return error;
  }
  if (path_.empty()) {
    return GuidanceError::kNotAContinuation;
  }
  // The new first segment as rounding leaves it: its start as given (a window starts where
  // no corner is rounded), its end trimmed if a corner follows it.
  PathSegment first = segments.front();
  if (config_.corner_radius_m > R(0) && segments.size() > 1 &&
      corner_between(segments[0], segments[1], config_.corner_radius_m).rounded) {
    first.line.end = corner_arc(segments[0], segments[1], config_.corner_radius_m).start;
  }
  const PathSegment& flown = path_.segments()[tracker_.segment_index()];
  const NedPoint a = segment_start(flown);
  const NedPoint b = segment_start(first);
  const Real tolerance_m = R(0.01);
  if (flown.kind != first.kind || m::abs(a.north_m - b.north_m) > tolerance_m ||
      m::abs(a.east_m - b.east_m) > tolerance_m || m::abs(a.down_m - b.down_m) > tolerance_m ||
      m::abs(segment_length_m(flown) - segment_length_m(first)) > tolerance_m) {
    return GuidanceError::kNotAContinuation;
  }
  const Real run_before_m = arc_run_before(tracker_.segment_index());
  load_path(segments);
  arc_run_before_m_ = run_before_m;
  dropped_progress_m = tracker_.rebase();
  // An output held for an invalid input is in the new path's terms too.
  last_.segment_index = 0;
  last_.progress_m -= dropped_progress_m;
  last_.complete = false;
  return GuidanceError::kOk;
}

void Guidance::shift_origin(std::int32_t north_m, std::int32_t east_m) {
  const Real north = Real(north_m);
  const Real east = Real(east_m);
  path_.translate(north, east);
  north_filter_.offset(-north);
  east_filter_.offset(-east);
  last_.closest.north_m -= north;
  last_.closest.east_m -= east;
}

GuidanceError Guidance::check_path(std::span<const PathSegment> segments) const {
  if (segments.empty()) {
    return GuidanceError::kEmptyPath;
  }
  if (segments.size() > kMaxPathSegments) {
    return GuidanceError::kPathTooLong;
  }
  for (const PathSegment& segment : segments) {
    if (validate(segment) != PathError::kOk) {
      return GuidanceError::kBadPathSegment;
    }
  }
  if (config_.corner_radius_m > R(0)) {
    // Checked before the path is touched: a refused path leaves the last one in place.
    if (check_corners(segments, config_.corner_radius_m).error != CornerError::kOk) {
      return GuidanceError::kCornerTooTight;
    }
    if (segments.size() + rounded_corners(segments, config_.corner_radius_m) > kMaxPathSegments) {
      return GuidanceError::kPathTooLong;
    }
  }
  return GuidanceError::kOk;
}

void Guidance::reset() {
  tracker_.reset();
  los_.reset();
  crab_.reset();
  alos_.reset();
  alos_sideslip_.reset();
  north_filter_.reset();
  east_filter_.reset();
  position_filtered_ = false;
  depth_rate_started_ = false;
  turn_accel_started_ = false;
  turn_accel_rps2_ = RF(0);
  reference_started_ = false;
  last_ = GuidanceOutput{};
}

NedPoint Guidance::filtered_position(const GuidanceInputs& inputs, Real dt_s) {
  NedPoint position = inputs.position;
  if (!(config_.position_filter_rps > R(0)) || config_.adaptive_los) {
    return position;
  }
  if (position_filtered_) {
    const Real jump =
        m::hypot(position.north_m - north_filter_.value(), position.east_m - east_filter_.value());
    if (jump > config_.position_filter_reset_m) {
      north_filter_.reset();
      east_filter_.reset();
    }
  } else {
    last_ground_north_mps_ = inputs.ground_north_mps;
    last_ground_east_mps_ = inputs.ground_east_mps;
  }
  const Real k = config_.position_filter_rps;
  const Real north_rate = R(0.5) * (last_ground_north_mps_ + inputs.ground_north_mps);
  const Real east_rate = R(0.5) * (last_ground_east_mps_ + inputs.ground_east_mps);
  position.north_m = north_filter_.step(position.north_m, north_rate, k, dt_s);
  position.east_m = east_filter_.step(position.east_m, east_rate, k, dt_s);
  last_ground_north_mps_ = inputs.ground_north_mps;
  last_ground_east_mps_ = inputs.ground_east_mps;
  position_filtered_ = true;
  return position;
}

Real Guidance::curvature_ahead(const TrackResult& track, Real progress_rate_mps) const {
  const Real entry = curvature_previewed(track, config_.turn_preview_s, progress_rate_mps);
  if (m::abs(entry) >= m::abs(track.query.curvature_per_m)) {
    return entry;  // the turn starts, tightens, reverses or holds ahead
  }
  return curvature_previewed(track, config_.turn_preview_s * config_.turn_preview_exit_fraction,
                             progress_rate_mps);
}

Real Guidance::curvature_previewed(const TrackResult& track, Real preview_s,
                                   Real progress_rate_mps) const {
  const SegmentQuery& q = track.query;
  if (!(preview_s > R(0))) {
    return q.curvature_per_m;
  }
  // The point preview_s of travel ahead along the path: the same curvature profile,
  // shifted in time, so a short arc still gets only its own turn.
  const auto segments = path_.segments();
  Real ahead_m = preview_s * m::abs(progress_rate_mps);
  Real left_m = segment_length_m(segments[track.segment_index]) - q.along_track_m;
  std::size_t i = track.segment_index;
  if (left_m > ahead_m) {
    return q.curvature_per_m;
  }
  while (i + 1 < segments.size()) {
    ahead_m = ahead_m - left_m;
    ++i;
    left_m = segment_length_m(segments[i]);
    if (left_m > ahead_m) {
      break;
    }
  }
  const PathSegment& s = segments[i];
  if (s.kind != SegmentKind::kArc) {
    return R(0);
  }
  const Real k = R(1) / s.arc.radius_m;
  return s.arc.direction == TurnDirection::kClockwise ? k : -k;
}

Real Guidance::heading_lead_rad(const TrackResult& track, Real progress_rate_mps) const {
  const auto segments = path_.segments();
  // Before a segment's start (the approach) the window starts at the vehicle, the gap to
  // the segment taken off it.
  const Real along_track_m = track.query.along_track_m;
  Real ahead_m = config_.heading_lead_s * m::abs(progress_rate_mps) + m::min(along_track_m, R(0));
  Real along_m = m::max(along_track_m, R(0));
  Real lead_rad = R(0);
  for (std::size_t i = track.segment_index; i < segments.size() && ahead_m > R(0); ++i) {
    const PathSegment& s = segments[i];
    const Real length_m = segment_length_m(s);
    const Real used_m = m::clamp(length_m - along_m, R(0), ahead_m);
    const Real weight = s.kind == SegmentKind::kArc ? short_arc_weight(i, length_m) : R(0);
    if (weight > R(0) && used_m > R(0)) {
      const Real turn_rad =
          used_m / s.arc.radius_m * weight * hard_turn_weight(progress_rate_mps, s.arc.radius_m);
      lead_rad = lead_rad + (s.arc.direction == TurnDirection::kClockwise ? turn_rad : -turn_rad);
    }
    ahead_m = ahead_m - used_m;
    along_m = R(0);
  }
  // Arcs of a few metres' radius (valid, if no vehicle flies them) must not turn the target
  // past the side the path turns to.
  return m::clamp(lead_rad, -m::kPi / R(2), m::kPi / R(2));
}

Real Guidance::hard_turn_weight(Real progress_rate_mps, Real radius_m) const {
  const Real max_rate_rps = config_.heading_reference.max_rate_rps;
  if (!(max_rate_rps > R(0))) {
    return R(1);  // no limit known: nothing to weigh the turn against
  }
  const Real from = R(kLeadRateFrom);
  const Real of_limit = m::abs(progress_rate_mps) / (radius_m * max_rate_rps);
  return m::clamp((of_limit - from) / (R(1) - from), R(0), R(1));
}

Real Guidance::arc_run_before(std::size_t index) const {
  const auto segments = path_.segments();
  if (index >= segments.size() || segments[index].kind != SegmentKind::kArc) {
    return R(0);
  }
  Real run_m = R(0);
  std::size_t first = index;
  while (first > 0 && run_m < kLeadArcNone && continues(segments[first - 1], segments[first])) {
    run_m = run_m + segment_length_m(segments[first - 1]);
    --first;
  }
  if (first == 0) {
    run_m = run_m + arc_run_before_m_;  // the pieces continue_path dropped
  }
  return m::min(run_m, kLeadArcNone);  // enough to weigh nothing; Q15.16 stays in range
}

Real Guidance::short_arc_weight(std::size_t index, Real length_m) const {
  const auto segments = path_.segments();
  if (!(length_m < kLeadArcNone)) {
    return R(0);  // a helix, a long arc: at once, without looking at the pieces around it
  }
  // Summed only until it weighs nothing: a helix's pieces add up to kilometres.
  Real run_m = length_m + arc_run_before(index);
  for (std::size_t i = index;
       i + 1 < segments.size() && run_m < kLeadArcNone && continues(segments[i], segments[i + 1]);
       ++i) {
    run_m = run_m + segment_length_m(segments[i + 1]);
  }
  if (!(run_m < kLeadArcNone)) {
    return R(0);
  }
  return m::clamp(R(2) - run_m / kLeadArcFull, R(0), R(1));
}

namespace {

/// The turn acceleration counts within this fraction of the look-ahead of the path (0.53 m
/// at Delta = 10.6 m, the convergence band's 0.5 m).
constexpr Real kTurnAccelBand = R(0.05);

/// Gain of a first-order low-pass of time constant tau_s stepped by dt_s, backward Euler:
/// stable for any dt.
Real low_pass_gain(Real tau_s, Real dt_s) {
  return dt_s / (tau_s + dt_s);
}

}  // namespace

Real Guidance::smoothed_turn_accel(Real curvature_per_m, Real progress_rate_mps, Real cross_track_m,
                                   Real dt_s) {
  if (!(config_.turn_accel_smoothing_s > R(0))) {
    return R(0);
  }
  if (turn_accel_started_) {
    Real raw = curvature_per_m * (progress_rate_mps - last_progress_rate_mps_) / dt_s;
    // Off the path the closest point's rate changes with the distance (R / rho) and the
    // intercept angle, not with the current: an approach and its overshoot are LOS's to fly
    // (fed there, the paper mission's overshoot after the approach grew from 0.66 to 0.70 m).
    if (m::abs(cross_track_m) > kTurnAccelBand * los_.lookahead_m()) {
      raw = R(0);
    }
    const Real gain = low_pass_gain(config_.turn_accel_smoothing_s, dt_s);
    turn_accel_rps2_ = turn_accel_rps2_ + m::mul<FineReal>(gain, raw - Real(turn_accel_rps2_));
  }
  last_progress_rate_mps_ = progress_rate_mps;
  turn_accel_started_ = true;
  return Real(turn_accel_rps2_);
}

GuidanceOutput Guidance::update(const GuidanceInputs& inputs, Real dt_s) {
  if (!(dt_s > R(0)) || !m::is_finite(dt_s) || !finite(inputs)) {
    GuidanceOutput held = last_;
    held.status = GuidanceStatus::kInvalidInput;
    held.segment_switched = false;
    return held;
  }
  const NedPoint position = filtered_position(inputs, dt_s);
  const TrackResult track = tracker_.update(path_.segments(), position);
  if (track.status != TrackStatus::kOk) {
    GuidanceOutput none{};
    none.status = GuidanceStatus::kNoPath;
    return none;
  }
  // The disturbance is seen from a new direction, unless the new segment is the next piece
  // of the same line or circle (a long segment split for the survey range).
  if (track.switched &&
      !(track.segment_index > 0 && continues(path_.segments()[track.segment_index - 1],
                                             path_.segments()[track.segment_index]))) {
    los_.reset_integral();
    alos_.reset();
  }
  const SegmentQuery& q = track.query;

  GuidanceOutput out;
  out.status = GuidanceStatus::kOk;
  out.path_course_rad = q.course_rad;
  out.cross_track_m = q.cross_track_m;
  out.vertical_track_m = q.vertical_track_m;
  out.depth_desired_m = q.depth_desired_m;
  out.progress_m = track.progress_m;
  out.closest = q.closest;
  out.segment_index = track.segment_index;
  out.segment_switched = track.switched;
  out.complete = track.complete;

  // LOS / ILOS, eqs. 43-44.
  const LosOutput los = los_.update(q.course_rad, q.cross_track_m, dt_s);
  out.course_desired_rad = los.course_desired_rad;
  out.ilos_integral_m = los.integral_m;

  // The crab angle: measured over ground, or ALOS's estimate from the track errors.
  Real tangential_mps = R(0);
  if (config_.adaptive_los) {
    const AdaptiveLosOutput a =
        alos_.update(q.cross_track_m, q.vertical_track_m, los_.lookahead_m(), dt_s);
    // The sideslip through the water measured, the current's part adapted (adaptive_los.hpp).
    const Real bound = config_.alos.max_crab_rad;
    const SideslipOutput sideslip = alos_sideslip_.update(
        inputs.surge_mps, inputs.sway_mps, bound, config_.crab.sideslip_time_constant_s, dt_s);
    out.crab_rad = m::clamp(sideslip.angle_rad + a.crab_rad, -bound, bound);
    // The sideslip's rate with the estimate's, as the LOS's crab rate (crab_compensation.hpp).
    out.crab_rate_rps = a.crab_rate_rps + sideslip.rate_rps;
    out.vertical_crab_rad = a.vertical_crab_rad;
    out.course_rad = m::wrap_pi(inputs.heading_rad + a.crab_rad);
    out.ground_speed_mps = m::hypot(inputs.surge_mps, inputs.sway_mps);  // through the water
    tangential_mps = out.ground_speed_mps * m::cos(out.course_rad - q.course_rad);
  } else {
    const CrabOutput crab =
        crab_.update(inputs.ground_north_mps, inputs.ground_east_mps, inputs.heading_rad, dt_s,
                     inputs.surge_mps, inputs.sway_mps);
    out.course_rad = crab.course_rad;
    out.ground_speed_mps = crab.ground_speed_mps;
    out.crab_rad = crab.crab_rad;
    out.crab_rate_rps = crab.crab_rate_rps;
    tangential_mps = inputs.ground_north_mps * m::cos(q.course_rad) +
                     inputs.ground_east_mps * m::sin(q.course_rad);
  }
  out.heading_desired_rad = m::wrap_pi(out.course_desired_rad - out.crab_rad);

  // Rate of the closest point along the path [m/s] and what follows from it.
  out.progress_rate_mps = q.progress_per_tangent * tangential_mps;
  out.depth_rate_desired_mps = q.depth_slope * out.progress_rate_mps;
  if (config_.depth_rate_slew_mps2 > R(0) || config_.depth_rate_smoothing_s > R(0)) {
    Real slewed = out.depth_rate_desired_mps;
    Real smooth = slewed;  // the first tick starts both at the path's own rate
    if (depth_rate_started_) {
      if (config_.depth_rate_slew_mps2 > R(0)) {
        const Real step = config_.depth_rate_slew_mps2 * dt_s;
        slewed = m::clamp(slewed, depth_rate_mps_ - step, depth_rate_mps_ + step);
      }
      smooth = slewed;
      if (config_.depth_rate_smoothing_s > R(0)) {
        const Real gain = low_pass_gain(config_.depth_rate_smoothing_s, dt_s);
        smooth = depth_rate_smooth_mps_ + gain * (slewed - depth_rate_smooth_mps_);
      }
    }
    depth_rate_mps_ = slewed;
    depth_rate_smooth_mps_ = smooth;
    depth_rate_started_ = true;
    out.depth_rate_desired_mps = smooth;
  }
  const Real curvature_per_m = curvature_ahead(track, out.progress_rate_mps);
  out.path_turn_rate_rps = curvature_per_m * out.progress_rate_mps;
  const Real turn_accel_rps2 =
      smoothed_turn_accel(curvature_per_m, out.progress_rate_mps, q.cross_track_m, dt_s);

  // Heading reference model, started from the vehicle's own heading so that the first
  // reference is not a step.
  if (!reference_started_) {
    reference_.reset(inputs.heading_rad, inputs.yaw_rate_rps);
    reference_started_ = true;
  }
  out.heading_rate_ff_rps =
      config_.path_rate_feedforward ? out.path_turn_rate_rps - out.crab_rate_rps : R(0);
  if (short_arcs_ && config_.heading_lead_s > R(0) && !config_.adaptive_los) {
    out.heading_lead_rad = heading_lead_rad(track, out.progress_rate_mps);
  }
  const Real target_rad = out.heading_lead_rad == R(0)
                              ? out.heading_desired_rad
                              : m::wrap_pi(out.heading_desired_rad + out.heading_lead_rad);
  const ReferenceOutput ref =
      reference_.update(target_rad, out.heading_rate_ff_rps, dt_s,
                        config_.path_rate_feedforward ? turn_accel_rps2 : R(0));
  out.heading_ref_rad = ref.angle_rad;
  out.heading_rate_ref_rps = ref.rate_rps;
  out.heading_accel_ref_rps2 = ref.accel_rps2;

  last_ = out;
  return out;
}

}  // namespace auv::core::inline AUV_CORE_VARIANT::guidance
