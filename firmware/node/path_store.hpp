// The paths a node can fly, by CMD_PATH id. The firmware has no file system, so its paths
// are built in; one more slot takes the mission uploaded over the bus (mission_link.hpp).
//
// | id  | path                                                        |
// |-----|-------------------------------------------------------------|
// | 1   | paper-spiral: the paper's 3-turn helix (guidance/paper_mission.hpp) |
// | 255 | uploaded: the last mission stored (empty until then) |
#pragma once

#include <cstdint>
#include <span>

#include "firmware/core/guidance/guidance.hpp"
#include "firmware/core/guidance/path.hpp"
#include "firmware/core/guidance/path_segment.hpp"
#include "firmware/protocol/mission_wire.hpp"

namespace auv::node {

namespace path_id {
inline constexpr std::uint8_t kNone = 0;  ///< no path selected
inline constexpr std::uint8_t kPaperSpiral = 1;
inline constexpr std::uint8_t kUploaded = 255;
}  // namespace path_id

/// The built-in path whose segments equal these exactly, or path_id::kNone. The bench
/// uses it to fly a scenario's path by id (and so over a real bus too).
[[nodiscard]] std::uint8_t builtin_path_id(std::span<const core::guidance::PathSegment> segments);

class PathStore {
 public:
  PathStore();

  /// The segments of a path id; empty for an unknown id or an empty upload slot.
  [[nodiscard]] std::span<const core::guidance::PathSegment> find(std::uint8_t id) const;

  /// Replaces the upload slot. false (the slot emptied): more than kMaxPathSegments, or a
  /// segment that does not validate.
  [[nodiscard]] bool store_upload(std::span<const core::guidance::PathSegment> segments);

  /// Replaces the upload slot with a mission's segments (mission_check.hpp converts them)
  /// and its speed. false (the slot emptied): a segment that does not convert, or too many.
  [[nodiscard]] bool store_upload(const protocol::mission::MissionView& mission);

  /// The speed the uploaded mission is to be flown at [m/s]; 0 when the slot holds none
  /// (empty, or segments stored without a mission).
  [[nodiscard]] float upload_speed_mps() const { return upload_speed_mps_; }

 private:
  core::guidance::Path<1> paper_spiral_{};
  core::guidance::Path<core::guidance::kMaxPathSegments> upload_{};
  float upload_speed_mps_ = 0.0f;
};

}  // namespace auv::node
