// A mission on the wire: the messages that ISO-TP (isotp.hpp) carries between an operator
// and the node, their byte layout, and the structural checks of decoding. Integers only
// (positions in cm, angles in urad), so that a decoded mission re-encodes to the same bytes:
// the node answers with the CRC-32 (IEEE) of its stored mission's encoding, and the sender
// compares it with its own. What the vehicle can fly is the node's check (mission_check.hpp).
//
// Little-endian. A mission upload (docs/protocol.md, "Missions"):
//
//   offset  size  field
//   0       1     service = 0x01 (upload)
//   1       1     format version = 1
//   2       2     mission id (u16, the operator's label, echoed)
//   4       1     segment count N, 1..64
//   5       1     flags, 0 (reserved)
//   6       2     speed through the water [mm/s] (u16)
//   8       2     deepest depth the mission may reach [cm] (u16)
//   10      29 N  segments:
//                   kind (u8): 0 line, 1 arc clockwise, 2 arc counter-clockwise
//                   line: north0 east0 down0 north1 east1 down1 [cm] (s32 each), 4 zero bytes
//                   arc:  centre north, centre east [cm] (s32), radius [cm] (u32), start
//                         bearing [urad] (s32, seen from the centre), sweep [urad] (u32,
//                         > 0, may exceed 2 pi), start depth [cm] (s32), depth change per
//                         turn [cm] (s32, > 0 descends)
//   10+29N  4     CRC-32 (IEEE) of bytes 0 .. 9+29N
//
// A read-back request is the one byte 0x02; the node answers with 0x82 followed by its
// stored mission's upload, byte for byte (so the operator compares it with what it sent).
// Every upload, and a read-back with nothing stored, is answered by an ack:
//
//   0  service = 0x81   1  result (MissionResult)   2  segment index at fault (0xFF: none)
//   3  mission id (u16) 5  segments stored (u8)     6  CRC-32 of the stored mission's
//                                                      encoding (u32; 0 when none is stored)
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

namespace auv::protocol::mission {

/// The transfer's two ids (ISO-TP, normal addressing): the operator sends on the first and
/// the node on the second, each its flow control too. Below every control frame's id.
inline constexpr std::uint32_t kOperatorId = 0x600;
inline constexpr std::uint32_t kNodeId = 0x608;

inline constexpr std::uint8_t kServiceUpload = 0x01;
inline constexpr std::uint8_t kServiceReadBack = 0x02;
inline constexpr std::uint8_t kServiceAck = 0x81;
inline constexpr std::uint8_t kServiceData = 0x82;
inline constexpr std::uint8_t kFormatVersion = 1;

inline constexpr std::size_t kMaxSegments = 64;
inline constexpr std::size_t kHeaderBytes = 10;
inline constexpr std::size_t kSegmentBytes = 29;
inline constexpr std::size_t kCrcBytes = 4;
inline constexpr std::size_t kAckBytes = 10;
inline constexpr std::uint8_t kNoIndex = 0xFF;

[[nodiscard]] constexpr std::size_t encoded_bytes(std::size_t segments) {
  return kHeaderBytes + kSegmentBytes * segments + kCrcBytes;
}
inline constexpr std::size_t kMaxMissionBytes = encoded_bytes(kMaxSegments);  // 1870
/// The read-back answer: 0x82, then the upload.
inline constexpr std::size_t kMaxReadBackBytes = 1 + kMaxMissionBytes;

enum class SegmentKind : std::uint8_t {
  kLine = 0,
  kArcClockwise = 1,
  kArcCounterClockwise = 2,
};

struct WireSegment {
  SegmentKind kind = SegmentKind::kLine;
  // line
  std::int32_t north0_cm = 0, east0_cm = 0, down0_cm = 0;
  std::int32_t north1_cm = 0, east1_cm = 0, down1_cm = 0;
  // arc
  std::int32_t centre_north_cm = 0, centre_east_cm = 0;
  std::uint32_t radius_cm = 0;
  std::int32_t start_bearing_urad = 0;
  std::uint32_t sweep_urad = 0;
  std::int32_t start_down_cm = 0;
  std::int32_t down_per_turn_cm = 0;

  friend bool operator==(const WireSegment&, const WireSegment&) = default;
};

struct WireMission {
  std::uint16_t id = 0;
  std::uint16_t speed_mmps = 0;
  std::uint16_t max_depth_cm = 0;
  std::uint8_t count = 0;
  std::array<WireSegment, kMaxSegments> segments{};

  [[nodiscard]] std::span<const WireSegment> active() const {
    return std::span<const WireSegment>(segments.data(), count);
  }
};

/// Why a mission was refused (the ack's result). The first group is decoding's; the second
/// the node's check of what the vehicle can fly (mission_check.hpp).
enum class MissionResult : std::uint8_t {
  kOk = 0,
  kTruncated = 1,   ///< length is not that of its segment count
  kBadService = 2,  ///< byte 0 is not a service the receiver takes
  kBadVersion = 3,
  kBadCrc = 4,
  kNoSegments = 5,
  kTooManySegments = 6,  ///< more than the node stores
  kBadKind = 7,
  kNotCanonical = 8,         ///< reserved bytes or flags not zero
  kBadSpeed = 20,            ///< beyond the vehicle's speeds
  kGap = 21,                 ///< a segment does not start within 0.5 m of where the last ended
  kTooTight = 22,            ///< an arc's radius, or its turn rate at the speed, beyond the vehicle
  kTooSteep = 23,            ///< a slope the vehicle cannot hold
  kDepthOutOfRange = 24,     ///< above the surface or below the mission's or the vehicle's limit
  kPositionOutOfRange = 25,  ///< beyond what the wire and both cores carry
  kDegenerate = 26,
  kCornerTooTight = 27,  ///< a leg shorter than the tangents of its rounded corners          ///< a
                         ///< line of no horizontal length, an arc of no radius or sweep
  kNoMission = 30,       ///< read-back with nothing stored
  kBusy = 31,            ///< not in IDLE or RUN: no upload is taken (BOOT, FAILSAFE, ABORT)
};

[[nodiscard]] std::string_view to_string(MissionResult result);

struct DecodeResult {
  MissionResult result = MissionResult::kOk;
  std::uint8_t index = kNoIndex;  ///< the segment at fault, if one is
};

/// Writes mission (its first count segments) in the upload layout with its CRC; returns the
/// bytes written, 0 when out is too small or count is 0 or above kMaxSegments.
[[nodiscard]] std::size_t encode(const WireMission& mission, std::span<std::uint8_t> out);

/// The CRC-32 of mission's upload encoding (what an ack carries).
[[nodiscard]] std::uint32_t crc_of(const WireMission& mission);

/// An upload read where it lies (no copy: a node has no room for a second mission on its
/// stack). parse() checks the whole layout, as decode() does; the accessors are valid only
/// after it said kOk, and only while the bytes stay.
class MissionView {
 public:
  [[nodiscard]] static DecodeResult parse(std::span<const std::uint8_t> bytes, MissionView& out);

  [[nodiscard]] std::uint16_t id() const;
  [[nodiscard]] std::uint8_t count() const { return bytes_[4]; }
  [[nodiscard]] std::uint16_t speed_mmps() const;
  [[nodiscard]] std::uint16_t max_depth_cm() const;
  [[nodiscard]] WireSegment segment(std::size_t index) const;
  /// The CRC-32 of the bytes before the CRC field, computed (equal to the field: parsed).
  [[nodiscard]] std::uint32_t crc() const;
  [[nodiscard]] std::span<const std::uint8_t> bytes() const { return bytes_; }

 private:
  std::span<const std::uint8_t> bytes_{};
};

/// Reads an upload; out is written only when the result is kOk. Checks the layout, not
/// what the vehicle can fly.
[[nodiscard]] DecodeResult decode(std::span<const std::uint8_t> bytes, WireMission& out);

struct Ack {
  MissionResult result = MissionResult::kOk;
  std::uint8_t index = kNoIndex;
  std::uint16_t id = 0;
  std::uint8_t count = 0;
  std::uint32_t crc = 0;
  friend bool operator==(const Ack&, const Ack&) = default;
};

[[nodiscard]] std::array<std::uint8_t, kAckBytes> encode_ack(const Ack& ack);
/// false when bytes are not an ack.
[[nodiscard]] bool decode_ack(std::span<const std::uint8_t> bytes, Ack& out);

}  // namespace auv::protocol::mission
