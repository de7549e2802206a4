// Built-in paths and the upload slot.
#include "firmware/node/path_store.hpp"

#include "firmware/node/mission_check.hpp"

#include "firmware/core/guidance/paper_mission.hpp"

namespace auv::node {
namespace {

namespace g = core::guidance;

bool same_point(const g::NedPoint& a, const g::NedPoint& b) {
  return a.north_m == b.north_m && a.east_m == b.east_m && a.down_m == b.down_m;
}

bool same_segment(const g::PathSegment& a, const g::PathSegment& b) {
  if (a.kind != b.kind) {
    return false;
  }
  if (a.kind == g::SegmentKind::kLine) {
    return same_point(a.line.start, b.line.start) && same_point(a.line.end, b.line.end);
  }
  const g::ArcGeometry& x = a.arc;
  const g::ArcGeometry& y = b.arc;
  return x.centre_north_m == y.centre_north_m && x.centre_east_m == y.centre_east_m &&
         x.radius_m == y.radius_m && x.start_bearing_rad == y.start_bearing_rad &&
         x.sweep_rad == y.sweep_rad && x.direction == y.direction &&
         x.start_depth_m == y.start_depth_m &&
         x.depth_change_per_turn_m == y.depth_change_per_turn_m;
}

}  // namespace

PathStore::PathStore() {
  (void)paper_spiral_.add(g::make_paper_spiral());  // a valid helix: cannot refuse
}

std::span<const g::PathSegment> PathStore::find(std::uint8_t id) const {
  switch (id) {
    case path_id::kPaperSpiral:
      return paper_spiral_.segments();
    case path_id::kUploaded:
      return upload_.segments();
    default:
      return {};
  }
}

bool PathStore::store_upload(std::span<const g::PathSegment> segments) {
  upload_.clear();
  upload_speed_mps_ = 0.0f;
  if (segments.size() > upload_.capacity()) {
    return false;
  }
  for (const g::PathSegment& s : segments) {
    if (upload_.add(s) != g::PathError::kOk) {
      upload_.clear();
      return false;
    }
  }
  return true;
}

bool PathStore::store_upload(const protocol::mission::MissionView& mission) {
  const bool stored = to_path(mission, upload_);
  // Divided, not multiplied by 0.001f: the quotient is correctly rounded, so 1800 mm/s is
  // 1.8f exactly as parameter 2 would hold it.
  upload_speed_mps_ = stored ? static_cast<float>(mission.speed_mmps()) / 1000.0f : 0.0f;
  return stored;
}

std::uint8_t builtin_path_id(std::span<const g::PathSegment> segments) {
  const g::SegmentResult spiral = g::make_paper_spiral();
  if (segments.size() == 1 && spiral.error == g::PathError::kOk &&
      same_segment(segments[0], spiral.segment)) {
    return path_id::kPaperSpiral;
  }
  return path_id::kNone;
}

}  // namespace auv::node
