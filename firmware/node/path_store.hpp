// The paths a node can fly, by CMD_PATH id. The firmware has no file system, so its paths
// are built in; one more slot takes the mission uploaded over the bus (mission_link.hpp).
//
// | id  | path                                                        |
// |-----|-------------------------------------------------------------|
// | 1   | paper-spiral: the paper's 3-turn helix (guidance/paper_mission.hpp) |
// | 255 | uploaded: the last mission stored (empty until then) |
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "firmware/core/guidance/guidance.hpp"
#include "firmware/core/guidance/path.hpp"
#include "firmware/core/guidance/path_segment.hpp"
#include "firmware/core/variant.hpp"
#include "firmware/node/node_parameters.hpp"
#include "firmware/protocol/mission_wire.hpp"

namespace auv::node::inline AUV_CORE_VARIANT {

/// The built-in path whose segments equal these exactly, or path_id::kNone. The bench
/// uses it to fly a scenario's path by id (and so over a real bus too).
[[nodiscard]] std::uint8_t builtin_path_id(std::span<const core::guidance::PathSegment> segments);

/// A path as the store holds it: an uploaded mission (integers, mission coordinates: any
/// size the mission check takes) or a built-in path (the core's segments, in the
/// coordinates of the grid origin (0, 0)). The flight's window (mission_window.hpp) is built
/// from either.
struct PathSource {
  std::span<const protocol::mission::WireSegment> mission;
  std::span<const core::guidance::PathSegment> local;
  [[nodiscard]] bool empty() const { return mission.empty() && local.empty(); }
};

class PathStore {
 public:
  PathStore();

  /// The path of an id; empty for an unknown id or an empty upload slot.
  [[nodiscard]] PathSource find(std::uint8_t id) const;

  /// Replaces the upload slot with a mission's segments (checked by mission_check.hpp) and
  /// its speed. false (the slot emptied): a segment that does not convert, or too many.
  /// The mission being flown is never overwritten (pin_upload): a mission uploaded in flight
  /// goes to the other of the two slots.
  [[nodiscard]] bool store_upload(const protocol::mission::MissionView& mission);

  /// Whether the flight reads the upload slot's mission (the node's flown window does,
  /// mission_window.hpp, as it moves on): true pins the slot that find(255) gives now.
  void pin_upload(bool flown);

  /// The speed the uploaded mission is to be flown at [m/s]; 0 when the slot holds none.
  [[nodiscard]] float upload_speed_mps() const { return slots_[stored_].speed_mps; }

 private:
  struct Slot {
    std::array<protocol::mission::WireSegment, protocol::mission::kMaxSegments> segments{};
    std::size_t count = 0;
    float speed_mps = 0.0f;
  };
  core::guidance::Path<1> paper_spiral_{};
  std::array<Slot, 2> slots_{};
  std::size_t stored_ = 0;  ///< the slot find(255) gives
  static constexpr std::size_t kNone = 2;
  std::size_t pinned_ = kNone;  ///< the slot the flight reads, kNone: none
};

}  // namespace auv::node::inline AUV_CORE_VARIANT
