// Path tracker: which segment the vehicle is on, and where on it.
//
// Holds the current segment index and, on arcs, the continuous swept angle of the previous
// closest point, so that a multi-turn helix is followed turn by turn: the closest point is
// unwrapped from the previous one and never jumps to another turn, even though every turn
// has the same horizontal projection. A segment is left when its progress s reaches its
// length; the last one then marks the path complete (sticky until reset) and keeps being
// tracked (a line is extended, an arc keeps circling at its end depth).
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include "firmware/core/guidance/ned.hpp"
#include "firmware/core/guidance/path_segment.hpp"
#include "firmware/core/real.hpp"

namespace auv::core::inline AUV_CORE_VARIANT::guidance {

enum class TrackStatus : std::uint8_t {
  kOk = 0,
  kEmptyPath,        ///< nothing to follow; state untouched
  kInvalidPosition,  ///< NaN or infinity in the position; state untouched
};

struct TrackResult {
  TrackStatus status = TrackStatus::kEmptyPath;
  SegmentQuery query;             ///< against the current segment
  std::size_t segment_index = 0;  ///< current segment
  Real progress_m = R(0);         ///< along the whole path: earlier lengths + query.along_track_m
  bool switched = false;          ///< the segment changed in this update
  bool complete = false;          ///< the end of the last segment has been reached
};

class PathTracker {
 public:
  /// Back to the first segment, no angle history, not complete.
  void reset();
  /// The path was replaced by one whose first segment is the current one (a window of a
  /// longer mission moved on, guidance.hpp): index and offset back to 0, not complete (more may
  /// follow), the arc history kept. Returns the offset dropped [m] (the progress of the segments
  /// left).
  Real rebase();

  /// Tracks `position` on `path`. The same path must be passed on every call until reset.
  [[nodiscard]] TrackResult update(std::span<const PathSegment> path, const NedPoint& position);

  // State, for telemetry and tests.
  [[nodiscard]] std::size_t segment_index() const { return segment_index_; }
  [[nodiscard]] Real segment_offset_m() const { return segment_offset_m_; }
  [[nodiscard]] const ArcHint& arc_hint() const { return hint_; }
  [[nodiscard]] bool complete() const { return complete_; }

 private:
  std::size_t segment_index_ = 0;
  Real segment_offset_m_ = R(0);  ///< summed lengths of the segments before the current one
  ArcHint hint_;
  bool complete_ = false;
};

}  // namespace auv::core::inline AUV_CORE_VARIANT::guidance
