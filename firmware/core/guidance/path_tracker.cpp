// Path tracker: segment switching and continuous helix tracking.
#include "firmware/core/guidance/path_tracker.hpp"

#include "firmware/core/math.hpp"

namespace auv::core::inline AUV_CORE_VARIANT::guidance {

namespace m = auv::core::math;

void PathTracker::reset() {
  segment_index_ = 0;
  segment_offset_m_ = R(0);
  hint_ = ArcHint{};
  complete_ = false;
}

Real PathTracker::rebase() {
  const Real dropped_m = segment_offset_m_;
  segment_index_ = 0;
  segment_offset_m_ = R(0);
  complete_ = false;
  return dropped_m;
}

TrackResult PathTracker::update(std::span<const PathSegment> path, const NedPoint& position) {
  TrackResult result;
  if (path.empty()) {
    result.status = TrackStatus::kEmptyPath;
    return result;
  }
  if (!m::is_finite(position.north_m) || !m::is_finite(position.east_m) ||
      !m::is_finite(position.down_m)) {
    result.status = TrackStatus::kInvalidPosition;
    return result;
  }
  if (segment_index_ >= path.size()) {
    // The path was shortened under us: restart rather than index out of range.
    reset();
  }

  // At most one pass per segment: several short segments may be passed in one update.
  SegmentQuery query;
  for (std::size_t pass = 0; pass < path.size(); ++pass) {
    const PathSegment& segment = path[segment_index_];
    query = query_segment(segment, position, hint_);
    hint_.valid = segment.kind == SegmentKind::kArc;
    hint_.swept_rad = query.swept_rad;

    const Real length_m = segment_length_m(segment);
    if (query.along_track_m < length_m) {
      break;
    }
    if (segment_index_ + 1 >= path.size()) {
      complete_ = true;
      break;
    }
    segment_offset_m_ += length_m;
    ++segment_index_;
    hint_ = ArcHint{};
    result.switched = true;
  }

  result.status = TrackStatus::kOk;
  result.query = query;
  result.segment_index = segment_index_;
  result.progress_m = segment_offset_m_ + query.along_track_m;
  result.complete = complete_;
  return result;
}

}  // namespace auv::core::inline AUV_CORE_VARIANT::guidance
