// The survey range's window over a mission.
#include "firmware/node/mission_window.hpp"

#include <cmath>

#include "firmware/contract/contract.hpp"
#include "firmware/core/guidance/corner_rounding.hpp"
#include "firmware/core/math.hpp"
#include "firmware/node/mission_check.hpp"
#include "firmware/node/node_real.hpp"
#include "firmware/protocol/integer_scaling.hpp"

namespace auv::node::inline AUV_CORE_VARIANT {

namespace g = core::guidance;
using protocol::mission::MissionResult;
using protocol::mission::SegmentKind;
using protocol::mission::WireSegment;

namespace {

constexpr std::int64_t kCmPerKm = 100'000;
constexpr std::int64_t kMmPerKm = 1'000'000;
constexpr int kFractionBits = 20;  // split points as fractions of 2^20 of a line

bool is_line(const WireSegment& s) {
  return s.kind == SegmentKind::kLine;
}

#if defined(AUV_CORE_FIXED)
// The fixed build measures a segment in integers (a line's mm, an arc's Q23.8): a survey
// line of 1,341 km is far beyond the core's Q15.16. Its pieces, at most 2 km, are Reals.
constexpr std::int64_t kMaxPieceMm = 2'000'000;
static_assert(MissionWindow::kMaxPieceM == core::R(2000.0));

/// ceil(length / 2 km), at least `least` (lengths below 2^32 mm: 32-bit divisions).
std::uint16_t pieces_for_mm(std::int64_t length_mm, std::uint16_t least) {
  const auto length = static_cast<std::uint32_t>(length_mm);
  const std::uint32_t n = (length + static_cast<std::uint32_t>(kMaxPieceMm) - 1) /
                          static_cast<std::uint32_t>(kMaxPieceMm);
  return n < least ? least : static_cast<std::uint16_t>(n);
}

std::int64_t arc_length_mm(const WireSegment& s) {
  const core::LargeReal length =
      core::fixed::mul<core::LargeReal>(from_cm(s.radius_cm), from_micro(s.sweep_urad));
  return to_mm(length);
}
#else
float line_length_m(const WireSegment& s) {
  const float dn = static_cast<float>(std::int64_t{s.north1_cm} - s.north0_cm) * 0.01f;
  const float de = static_cast<float>(std::int64_t{s.east1_cm} - s.east0_cm) * 0.01f;
  return std::hypot(dn, de);
}

float arc_length_m(const WireSegment& s) {
  return static_cast<float>(s.radius_cm) * 0.01f * static_cast<float>(s.sweep_urad) * 1e-6f;
}
#endif

/// a + (b - a) q / 2^20, rounded to the nearest (an arithmetic shift floors).
std::int64_t between(std::int64_t a, std::int64_t b, std::int64_t q) {
  return a + (((b - a) * q + (std::int64_t{1} << (kFractionBits - 1))) >> kFractionBits);
}

/// sweep j / n [urad] (j <= n <= 65535), rounded to the nearest; in 32 bits (a 64-bit
/// division would link libgcc's __udivmoddi4 and its unwinding table into the images).
std::int64_t sweep_part(std::uint32_t sweep, std::uint32_t j, std::uint32_t n) {
  const std::uint32_t whole = sweep / n * j;               // <= sweep
  const std::uint32_t rest = (sweep % n * j + n / 2) / n;  // (n - 1) j + n / 2 < 2^32
  return std::int64_t{whole} + rest;
}

bool within(core::Real v, core::Real bound) {
  return v >= -bound && v <= bound;
}

/// Every coordinate of the piece within reach of its origin.
bool in_reach(const g::PathSegment& s, core::Real reach_m) {
  if (s.kind == g::SegmentKind::kLine) {
    return within(s.line.start.north_m, reach_m) && within(s.line.start.east_m, reach_m) &&
           within(s.line.end.north_m, reach_m) && within(s.line.end.east_m, reach_m);
  }
  const core::Real r = s.arc.radius_m;
  return within(core::math::abs(s.arc.centre_north_m) + r, reach_m) &&
         within(core::math::abs(s.arc.centre_east_m) + r, reach_m);
}

}  // namespace

void MissionWindow::clear() {
  mission_ = {};
  local_ = {};
  count_ = 0;
  first_ = previous_first_ = PieceRef{};
  at_end_ = false;
  offset_mm_ = 0;
}

WindowResult MissionWindow::start(std::span<const WireSegment> mission, core::Real corner_radius_m,
                                  GridOrigin origin) {
  clear();
  if (mission.empty() || mission.size() > piece_counts_.size()) {
    return mission.empty() ? WindowResult::kEmpty : WindowResult::kTooMany;
  }
  mission_ = mission;
  corner_radius_m_ = corner_radius_m;
  origin_ = origin;
  for (std::size_t i = 0; i < mission.size(); ++i) {
    piece_counts_[i] = 1;  // piece_count reads the counts of neither neighbour
  }
  for (std::size_t i = 0; i < mission.size(); ++i) {
    piece_counts_[i] = piece_count(i);
  }
  if (!build(PieceRef{})) {
    clear();
    return WindowResult::kOutOfReach;
  }
  return WindowResult::kOk;
}

WindowResult MissionWindow::start_local(std::span<const g::PathSegment> path,
                                        core::Real corner_radius_m, GridOrigin origin) {
  clear();
  if (path.empty() || path.size() > kMaxPieces) {
    return path.empty() ? WindowResult::kEmpty : WindowResult::kTooMany;
  }
  local_ = path;
  corner_radius_m_ = corner_radius_m;
  origin_ = origin;
  for (std::size_t i = 0; i < path.size(); ++i) {
    pieces_[i] = path[i];
    if (origin.north_km != 0 || origin.east_km != 0) {
      g::translate(pieces_[i], kilometres_as_metres(origin.north_km),
                   kilometres_as_metres(origin.east_km));
    }
    refs_[i] = PieceRef{static_cast<std::uint8_t>(i), 0};
  }
  count_ = path.size();
  at_end_ = true;
  index_pieces();
  return WindowResult::kOk;
}

core::Real MissionWindow::tangent_m(std::size_t segment, bool at_start) const {
  if (!(corner_radius_m_ > core::R(0))) {
    return core::R(0);
  }
  const std::size_t a = at_start ? segment - 1 : segment;
  if ((at_start && segment == 0) || a + 1 >= mission_.size() || !is_line(mission_[a]) ||
      !is_line(mission_[a + 1])) {
    return core::R(0);
  }
  // In a frame at the waypoint: the corner does not depend on where the origin is.
  const std::int64_t north_cm = mission_[a].north1_cm;
  const std::int64_t east_cm = mission_[a].east1_cm;
  g::PathSegment before;
  g::PathSegment after;
  // Each line seen near the waypoint (near_end: the whole of it in the float build).
  if (to_segment(near_end(mission_[a], true), north_cm, east_cm, before) != MissionResult::kOk ||
      to_segment(near_end(mission_[a + 1], false), north_cm, east_cm, after) !=
          MissionResult::kOk) {
    return core::R(0);
  }
  return corner_tangent_m(g::corner_between(before, after, corner_radius_m_), corner_radius_m_);
}

std::uint16_t MissionWindow::piece_count(std::size_t segment) const {
  const WireSegment& s = mission_[segment];
#if defined(AUV_CORE_FIXED)
  if (is_line(s)) {
    const std::int64_t length_mm = line_length_mm(s);
    const std::int64_t straight_mm =
        length_mm - to_mm(tangent_m(segment, true)) - to_mm(tangent_m(segment, false));
    if (!(straight_mm >= to_mm(kMinStraightM))) {
      return 1;
    }
    return pieces_for_mm(length_mm, 2);
  }
  return pieces_for_mm(arc_length_mm(s), 1);
#else
  if (is_line(s)) {
    const float length_m = line_length_m(s);
    const float straight_m = length_m - tangent_m(segment, true) - tangent_m(segment, false);
    if (!(straight_m >= kMinStraightM)) {
      return 1;
    }
    const float n = std::ceil(length_m / kMaxPieceM);
    return static_cast<std::uint16_t>(n < 2.0f ? 2.0f : n);
  }
  const float n = std::ceil(arc_length_m(s) / kMaxPieceM);
  return static_cast<std::uint16_t>(n < 1.0f ? 1.0f : n);
#endif
}

g::PathSegment MissionWindow::whole_segment(const WireSegment& s) const {
  const std::int64_t origin_north_cm = std::int64_t{origin_.north_km} * kCmPerKm;
  const std::int64_t origin_east_cm = std::int64_t{origin_.east_km} * kCmPerKm;
  g::PathSegment out;
  const MissionResult converted = to_segment(s, origin_north_cm, origin_east_cm, out);
  AUV_EXPECTS(converted == MissionResult::kOk);  // checked when stored: every segment converts
  return out;
}

g::PathSegment MissionWindow::local_piece(PieceRef ref) const {
  const WireSegment& s = mission_[ref.segment];
  const std::int64_t n = piece_counts_[ref.segment];
  const std::int64_t j = ref.index;
  if (is_line(s)) {
    // Split evenly over the straight part, at exact points (mm) of the line.
    const std::int64_t origin_north_mm = std::int64_t{origin_.north_km} * kMmPerKm;
    const std::int64_t origin_east_mm = std::int64_t{origin_.east_km} * kMmPerKm;
    const auto point = [&](std::int64_t q) {
      const std::int64_t north_mm =
          between(std::int64_t{s.north0_cm} * 10, std::int64_t{s.north1_cm} * 10, q);
      const std::int64_t east_mm =
          between(std::int64_t{s.east0_cm} * 10, std::int64_t{s.east1_cm} * 10, q);
      const std::int64_t down_mm =
          between(std::int64_t{s.down0_cm} * 10, std::int64_t{s.down1_cm} * 10, q);
      return g::NedPoint{from_mm(north_mm - origin_north_mm), from_mm(east_mm - origin_east_mm),
                         from_mm(down_mm)};
    };
#if defined(AUV_CORE_FIXED)
    // In integers throughout (the line may be 1,341 km long): at = t_start + straight k / n
    // [mm], then at / length in 2^-20 (each quotient well within 32 bits).
    const std::int64_t length_mm = line_length_mm(s);
    const std::int64_t t_start_mm = to_mm(tangent_m(ref.segment, true));
    const std::int64_t straight_mm = length_mm - t_start_mm - to_mm(tangent_m(ref.segment, false));
    const auto fraction = [&](std::int64_t k) -> std::int64_t {
      if (k <= 0) {
        return 0;
      }
      if (k >= n) {
        return std::int64_t{1} << kFractionBits;
      }
      const std::int64_t at_mm = t_start_mm + core::fixed::divide_rounded(straight_mm * k, n);
      return core::fixed::divide_rounded(at_mm << kFractionBits, length_mm);
    };
    g::PathSegment out;
    out.kind = g::SegmentKind::kLine;
    out.line.start = point(fraction(j));
    out.line.end = point(fraction(j + 1));
    return out;
#else
    g::PathSegment out = whole_segment(s);
    if (n <= 1) {
      return out;
    }
    const float length_m = line_length_m(s);
    const float t_start_m = tangent_m(ref.segment, true);
    const float straight_m = length_m - t_start_m - tangent_m(ref.segment, false);
    const auto fraction = [&](std::int64_t k) -> std::int64_t {
      if (k <= 0) {
        return 0;
      }
      if (k >= n) {
        return std::int64_t{1} << kFractionBits;
      }
      const float at_m = t_start_m + straight_m * static_cast<float>(k) / static_cast<float>(n);
      return protocol::nearest_integer(at_m / length_m *
                                       static_cast<float>(std::int64_t{1} << kFractionBits));
    };
    if (j > 0) {
      out.line.start = point(fraction(j));
    }
    if (j + 1 < n) {
      out.line.end = point(fraction(j + 1));
    }
    return out;
#endif
  }
  g::PathSegment out = whole_segment(s);
  if (n <= 1) {
    return out;
  }
  // An arc by sweep, at exact bearings (urad).
  const auto pieces = static_cast<std::uint32_t>(n);
  const std::int64_t from = sweep_part(s.sweep_urad, static_cast<std::uint32_t>(j), pieces);
  const std::int64_t to = sweep_part(s.sweep_urad, static_cast<std::uint32_t>(j + 1), pieces);
  const std::int64_t sign = s.kind == SegmentKind::kArcClockwise ? 1 : -1;
  const std::int64_t bearing_urad = std::int64_t{s.start_bearing_urad} + sign * from;
#if defined(AUV_CORE_FIXED)
  // Q15.16's step is the same at every angle below its 32,768 rad (a bearing here is at
  // most 6,500): one rounding, then the core's reduction into (-pi, pi].
  out.arc.start_bearing_rad = core::math::wrap_pi(from_micro(bearing_urad));
  out.arc.sweep_rad = from_micro(to - from);
  // The depth at the piece's start: down_per_turn (from / 2 pi) [cm], rounded once.
  const core::Real turns_done = core::math::div<core::Real>(from_micro(from), core::math::kTwoPi);
  out.arc.start_depth_m = from_cm(s.start_down_cm) + from_cm(s.down_per_turn_cm) * turns_done;
#else
  // Reduced to about (-pi, pi] before it becomes a float (after hundreds of turns a float's
  // step would be 3e-5 rad): whole turns of 6,283,185 urad off in integers, their
  // 0.307 urad each in float.
  const std::int64_t turns =
      protocol::nearest_integer(static_cast<float>(bearing_urad) / 6283185.307f);
  out.arc.start_bearing_rad = static_cast<float>(bearing_urad - turns * 6283185) * 1e-6f -
                              static_cast<float>(turns) * 3.07179586e-7f;
  out.arc.sweep_rad = static_cast<float>(to - from) * 1e-6f;
  constexpr float kTwoPi = 6.28318530718f;
  out.arc.start_depth_m =
      static_cast<float>(s.start_down_cm) * 0.01f +
      static_cast<float>(s.down_per_turn_cm) * 0.01f * (static_cast<float>(from) * 1e-6f / kTwoPi);
#endif
  return out;
}

bool MissionWindow::next(PieceRef& ref) const {
  if (ref.index + 1 < piece_counts_[ref.segment]) {
    ++ref.index;
    return true;
  }
  if (static_cast<std::size_t>(ref.segment) + 1 < mission_.size()) {
    ++ref.segment;
    ref.index = 0;
    return true;
  }
  return false;
}

bool MissionWindow::build(PieceRef from) {
  count_ = 0;
  at_end_ = false;
  PieceRef ref = from;
  core::Real length_m = core::R(0);
  bool reached_end = false;
  while (count_ < kMaxPieces) {
    const g::PathSegment piece = local_piece(ref);
    const core::Real piece_m = g::segment_length_m(piece);
    if (!in_reach(piece, kReachM) || (count_ > 0 && length_m + piece_m > kMaxLengthM)) {
      break;
    }
    pieces_[count_] = piece;
    refs_[count_] = ref;
    ++count_;
    length_m += piece_m;
    if (!next(ref)) {
      reached_end = true;
      break;
    }
  }
  if (count_ == 0) {
    return false;
  }
  mark_cuts();
  if (reached_end) {
    at_end_ = true;
  } else {
    // End at the last cut, with another cut before it for the next window to start at.
    std::size_t end = 0;
    std::size_t cuts = 0;
    for (std::size_t i = 1; i < count_; ++i) {
      if (cut_before_[i]) {
        ++cuts;
        if (cuts >= 2) {
          end = i;
        }
      }
    }
    if (end == 0) {
      count_ = 0;
      return false;
    }
    count_ = end;
  }
  index_legs();  // of the pieces kept (their cuts stand: a prefix's are the same)
  return true;
}

void MissionWindow::index_pieces() {
  mark_cuts();
  index_legs();
}

void MissionWindow::mark_cuts() {
  for (std::size_t i = 0; i < count_; ++i) {
    cut_before_[i] =
        i == 0 || !g::corner_between(pieces_[i - 1], pieces_[i], corner_radius_m_).rounded;
  }
}

void MissionWindow::index_legs() {
  // The core's index of each piece once its corners are rounded (round_corners).
  std::size_t index = 0;
  for (std::size_t i = 0; i < count_; ++i) {
    rounded_index_[i] = static_cast<std::uint8_t>(index);
    const bool rounded_after = i + 1 < count_ && !cut_before_[i + 1];
    core::Real trimmed_m = g::segment_length_m(pieces_[i]);
    if (i > 0 && !cut_before_[i]) {
      trimmed_m -= g::corner_between(pieces_[i - 1], pieces_[i], corner_radius_m_).tangent_m;
    }
    if (rounded_after) {
      trimmed_m -= g::corner_between(pieces_[i], pieces_[i + 1], corner_radius_m_).tangent_m;
    }
    leg_kept_[i] = pieces_[i].kind != g::SegmentKind::kLine || trimmed_m > core::R(0.001);
    index += (leg_kept_[i] ? 1 : 0) + (rounded_after ? 1 : 0);
  }
}

bool MissionWindow::move_origin(GridOrigin to, std::int32_t& north_m, std::int32_t& east_m) {
  north_m = (to.north_km - origin_.north_km) * 1000;
  east_m = (to.east_km - origin_.east_km) * 1000;
  origin_ = to;
  // As the core moves its copy: the same operation on the same floats.
  for (std::size_t i = 0; i < count_; ++i) {
    g::translate(pieces_[i], core::Real(north_m), core::Real(east_m));
  }
  return count_ == 0 || in_reach(pieces_[0], kReachM);
}

bool MissionWindow::move_on(std::size_t core_index) {
  if (mission_.empty()) {
    return false;  // a local path, or nothing
  }
  for (std::size_t i = 1; i < count_; ++i) {
    if (cut_before_[i] && leg_kept_[i] && rounded_index_[i] == core_index) {
      previous_first_ = first_;
      const PieceRef from = refs_[i];
      if (!build(from)) {
        const bool restored = build(previous_first_);
        (void)restored;
        return false;
      }
      first_ = from;
      return true;
    }
  }
  return false;
}

void MissionWindow::moved_on(core::Real dropped_progress_m) {
  offset_mm_ += to_mm(dropped_progress_m);
}

MissionProgress mission_progress(std::int64_t offset_mm, core::Real window_m) {
#if defined(AUV_CORE_FIXED)
  const std::int64_t mm = offset_mm + to_mm(window_m);
  return {protocol::steps_to_float(mm, 1000), from_mm<core::LargeReal>(mm)};
#else
  const float m = static_cast<float>(offset_mm) * 0.001f + window_m;
  return {m, m};
#endif
}

void MissionWindow::stay() {
  first_ = previous_first_;
  const bool restored = build(first_);
  (void)restored;
}

std::uint8_t MissionWindow::mission_segment(std::size_t core_index) const {
  // A corner's arc leads into the segment after it: the leg before it has ended there (a
  // SEGMENT_END switch happens where the arc starts).
  for (std::size_t i = 0; i < count_; ++i) {
    const std::size_t leg = rounded_index_[i];
    const bool arc_after = i + 1 < count_ && !cut_before_[i + 1];
    if (leg_kept_[i] && core_index == leg) {
      return refs_[i].segment;
    }
    const std::size_t arc = leg + (leg_kept_[i] ? 1 : 0);
    if (arc_after && core_index == arc) {
      return refs_[i + 1].segment;
    }
  }
  return count_ > 0 ? refs_[count_ - 1].segment : 0;
}

}  // namespace auv::node::inline AUV_CORE_VARIANT
