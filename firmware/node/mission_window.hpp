// The survey range (issue 11 part 2; docs/protocol.md "Survey range"): a mission may reach
// +-1,000 km from its origin, but the cores only ever see a window of it near the vehicle,
// in coordinates relative to the navigation's origin (NAV_ORIGIN, a point of the 1 km grid
// within ~1.5 km of the vehicle), so that both cores hold every position they compute with
// (the fixed core's Q15.16 ends at 32 km, a float's step is 1 mm at 16 km).
//
// Pieces: each segment of the mission (integers, mission coordinates) is split into pieces
// of at most kMaxPieceM: lines into at least two (so that every leg has a place where no
// corner is rounded, a "cut"), evenly over their straight part (between the tangents of the
// corners rounded at their ends, so that every piece holds its corner); arcs by sweep. The
// split points are exact integers (mm on lines, urad on arcs) computed in a frame of the
// segment's own, so the same piece is the same wherever the window and the origin are.
//
// The window: the pieces from one that starts at a cut, as many as fit (kMaxPieces, every
// coordinate within kReachM of the origin, kMaxLengthM long), ending at a cut or at the
// mission's end. When the core's tracker reaches a later piece that starts at a cut, the
// window moves on to start there (Autopilot::continue_path: nothing restarts, the progress
// of the pieces left behind joins progress_offset_mm()). When the origin moves by whole
// kilometres the pieces are re-expressed and the core moved by the same whole metres
// (Autopilot::shift_origin).
//
// A path given in local coordinates (the built-in paths) is its own window: it never moves
// on, only with the origin.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "firmware/core/autopilot/autopilot.hpp"
#include "firmware/core/guidance/path_segment.hpp"
#include "firmware/core/variant.hpp"
#include "firmware/protocol/mission_wire.hpp"

namespace auv::node::inline AUV_CORE_VARIANT {

/// The navigation's origin, a point of the 1 km grid in mission coordinates (NAV_ORIGIN).
struct GridOrigin {
  std::int32_t north_km = 0;
  std::int32_t east_km = 0;
  friend bool operator==(const GridOrigin&, const GridOrigin&) = default;
};

/// A piece of a mission: piece `index` of segment `segment`.
struct PieceRef {
  std::uint8_t segment = 0;
  std::uint16_t index = 0;
  friend bool operator==(const PieceRef&, const PieceRef&) = default;
};

enum class WindowResult : std::uint8_t {
  kOk = 0,
  kEmpty,       ///< no segments
  kTooMany,     ///< a local path beyond kMaxPieces
  kOutOfReach,  ///< no window fits here: the mission's next pieces too far from the origin
};

class MissionWindow {
 public:
  static constexpr core::Real kMaxPieceM = core::R(2000.0);
  static constexpr std::size_t kMaxPieces = 32;  ///< 63 segments at most once rounded
  static constexpr core::Real kReachM = core::R(16000.0);
  static constexpr core::Real kMaxLengthM = core::R(24000.0);
  /// A leg whose straight part (between its corners' tangents) is shorter is not split.
  static constexpr core::Real kMinStraightM = core::R(1.0);

  /// A mission in mission coordinates, flown from its first piece. The segments must stay
  /// where they are while it is flown (PathStore's). corner_radius_m: the core's (0: none).
  [[nodiscard]] WindowResult start(std::span<const protocol::mission::WireSegment> mission,
                                   core::Real corner_radius_m, GridOrigin origin);
  /// A path in the coordinates of the grid origin (0, 0): the whole of it is the window.
  [[nodiscard]] WindowResult start_local(std::span<const core::guidance::PathSegment> path,
                                         core::Real corner_radius_m, GridOrigin origin);
  void clear();

  /// The window's pieces relative to origin(), for Autopilot::set_path / continue_path.
  [[nodiscard]] std::span<const core::guidance::PathSegment> pieces() const {
    return std::span<const core::guidance::PathSegment>(pieces_.data(), count_);
  }
  [[nodiscard]] bool empty() const { return count_ == 0; }
  [[nodiscard]] GridOrigin origin() const { return origin_; }

  /// The origin moved to `to`: the pieces re-expressed; the core must shift_origin by
  /// (north_m, east_m), whatever this returns. false: the window's first piece is beyond
  /// the reach around the new origin (the vehicle far off its path).
  bool move_origin(GridOrigin to, std::int32_t& north_m, std::int32_t& east_m);

  /// After a step on the core's (rounded) segment core_index: true when that segment is a
  /// piece after a cut, and pieces() now hold the window from it (give them to
  /// Autopilot::continue_path, then moved_on() or, if refused, stay()).
  [[nodiscard]] bool move_on(std::size_t core_index);
  void moved_on(core::Real dropped_progress_m);
  void stay();

  /// The window ends where the mission does (the core's completion is the mission's).
  [[nodiscard]] bool at_end() const { return at_end_; }
  /// Progress of the pieces the window left behind [mm].
  [[nodiscard]] std::int64_t progress_offset_mm() const { return offset_mm_; }
  /// The mission's segment the core's segment core_index belongs to (a corner's arc to the
  /// segment after it: the leg before it ends where the arc starts).
  [[nodiscard]] std::uint8_t mission_segment(std::size_t core_index) const;
  /// Segments of the mission (or the local path) the window is over.
  [[nodiscard]] std::size_t source_size() const {
    return mission_.empty() ? local_.size() : mission_.size();
  }
  /// The piece the window starts at.
  [[nodiscard]] PieceRef first() const { return first_; }

 private:
  /// Builds the window from `from` at origin_; false (count_ 0) when none fits.
  bool build(PieceRef from);
  [[nodiscard]] std::uint16_t piece_count(std::size_t segment) const;
  /// The corner tangent [m] where segment i starts (`at_start`) or ends; 0 without a corner.
  [[nodiscard]] core::Real tangent_m(std::size_t segment, bool at_start) const;
  [[nodiscard]] core::guidance::PathSegment local_piece(PieceRef ref) const;
  /// A whole segment of the mission relative to origin_ (an arc's, or the float build's line).
  [[nodiscard]] core::guidance::PathSegment whole_segment(
      const protocol::mission::WireSegment& s) const;
  [[nodiscard]] bool next(PieceRef& ref) const;
  /// The cuts, the core's index of each piece once rounded, and the legs kept.
  void index_pieces();
  void mark_cuts();
  void index_legs();

  std::span<const protocol::mission::WireSegment> mission_{};
  std::span<const core::guidance::PathSegment> local_{};
  core::Real corner_radius_m_ = core::R(0);
  GridOrigin origin_{};
  std::array<std::uint16_t, protocol::mission::kMaxSegments> piece_counts_{};

  std::array<core::guidance::PathSegment, kMaxPieces> pieces_{};
  std::array<PieceRef, kMaxPieces> refs_{};
  std::array<std::uint8_t, kMaxPieces> rounded_index_{};  ///< the core's index of each leg
  std::array<bool, kMaxPieces> cut_before_{};
  std::array<bool, kMaxPieces> leg_kept_{};  ///< not consumed whole by its corners
  std::size_t count_ = 0;
  PieceRef first_{};
  PieceRef previous_first_{};
  bool at_end_ = false;
  std::int64_t offset_mm_ = 0;
};

/// The origin moved: the window and the autopilot's copy of its pieces with it. Autopilot:
/// core::Autopilot (of either build), or a test's guidance.
template <class Autopilot>
void move_origin(MissionWindow& window, Autopilot& autopilot, GridOrigin origin) {
  if (origin == window.origin()) {
    return;
  }
  std::int32_t north_m = 0;
  std::int32_t east_m = 0;
  // Beyond the reach around the new origin the window only moves on later: the core's copy
  // moves all the same (the pieces it flies stay within its range).
  (void)window.move_origin(origin, north_m, east_m);
  autopilot.shift_origin(north_m, east_m);
}

/// The progress along the whole mission: the pieces the window left behind and the core's
/// along its window. `wire_m` for TLM_GUIDANCE, `monitor_m` for the monitors; the fixed
/// build sums in millimetres (the core's Real ends at 32 km, a mission's progress does not).
struct MissionProgress {
  float wire_m = 0.0f;
  core::LargeReal monitor_m = core::RL(0);
};
[[nodiscard]] MissionProgress mission_progress(std::int64_t offset_mm, core::Real window_m);

/// After a step: the telemetry in the mission's terms (progress, completion, the mission's
/// segment), then the window moved on where it can. The progress also into `progress` (in
/// the fixed build t.progress_m saturates at the Real's 32 km; `progress` does not). false: the
/// autopilot refused the next window (its rounding and the window's would disagree), or the core
/// came to the end of a window that is not the mission's end (it could not move on): the path ahead
/// is not flown as planned, and the caller must not fly on.
template <class Autopilot>
[[nodiscard]] bool follow_window(MissionWindow& window, Autopilot& autopilot,
                                 core::AutopilotTelemetry& t, MissionProgress& progress) {
  const std::size_t core_index = t.segment_index;
  const bool stranded = t.complete && !window.at_end();
  progress = mission_progress(window.progress_offset_mm(), t.progress_m);
  t.progress_m = core::Real(progress.monitor_m);
  t.complete = t.complete && window.at_end();
  t.segment_index = window.mission_segment(core_index);
  if (!window.move_on(core_index)) {
    return !stranded;
  }
  core::Real dropped_m = core::R(0);
  if (autopilot.continue_path(window.pieces(), dropped_m) != core::AutopilotError::kOk) {
    window.stay();
    return false;
  }
  window.moved_on(dropped_m);
  return true;
}

}  // namespace auv::node::inline AUV_CORE_VARIANT
