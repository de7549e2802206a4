// Built-in paths and the upload slot.
#include "firmware/node/path_store.hpp"

#include <cstdint>

#include "firmware/core/guidance/paper_mission.hpp"
#include "firmware/node/mission_check.hpp"
#include "firmware/protocol/integer_scaling.hpp"

namespace auv::node::inline AUV_CORE_VARIANT {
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

PathSource PathStore::find(std::uint8_t id) const {
  PathSource source;
  switch (id) {
    case path_id::kPaperSpiral:
      source.local = paper_spiral_.segments();
      break;
    case path_id::kUploaded: {
      const Slot& slot = slots_[stored_];
      source.mission =
          std::span<const protocol::mission::WireSegment>(slot.segments.data(), slot.count);
      break;
    }
    default:
      break;
  }
  return source;
}

bool PathStore::store_upload(const protocol::mission::MissionView& mission) {
  const std::size_t target = pinned_ == stored_ ? 1 - stored_ : stored_;
  stored_ = target;
  Slot& slot = slots_[target];
  slot.count = 0;
  slot.speed_mps = 0.0f;
  if (mission.count() > slot.segments.size()) {
    return false;
  }
  for (std::size_t i = 0; i < mission.count(); ++i) {
    const protocol::mission::WireSegment s = mission.segment(i);
    g::PathSegment converted;
    if (to_local_segment(s, converted) != protocol::mission::MissionResult::kOk) {
      slot.count = 0;
      return false;
    }
    slot.segments[i] = s;
  }
  slot.count = mission.count();
  // Divided, not multiplied by 0.001f: the quotient is correctly rounded, so 1800 mm/s is
  // 1.8f exactly as parameter 2 would hold it.
  // The float nearest to mm/s / 1000 (as the float division gives it), in integers.
  slot.speed_mps = protocol::steps_to_float(mission.speed_mmps(), 1000);
  return true;
}

void PathStore::pin_upload(bool flown) {
  pinned_ = flown ? stored_ : kNone;
}

std::uint8_t builtin_path_id(std::span<const g::PathSegment> segments) {
  const g::SegmentResult spiral = g::make_paper_spiral();
  if (segments.size() == 1 && spiral.error == g::PathError::kOk &&
      same_segment(segments[0], spiral.segment)) {
    return path_id::kPaperSpiral;
  }
  return path_id::kNone;
}

}  // namespace auv::node::inline AUV_CORE_VARIANT
