// Enumerated signal values shared by the table (DBC labels) and the typed messages.
#pragma once

#include <cstdint>

namespace auv::protocol {

/// Mode the node reports in NODE_STATUS.
enum class NodeMode : std::uint8_t { Boot = 0, Idle = 1, Run = 2, Abort = 3, Failsafe = 4 };

/// Mode an operator asks for in CMD_MODE (the same numbers as NodeMode).
enum class ModeRequest : std::uint8_t { Idle = 1, Run = 2, Abort = 3 };

/// When CMD_PATH in RUN puts its path in the place of the one being flown (in IDLE a
/// CMD_PATH selects the path for the next run, whatever this says).
enum class PathSwitch : std::uint8_t {
  AtOnce = 0,      ///< on the tick after the command
  SegmentEnd = 1,  ///< when the vehicle leaves the segment it is on (or completes the path)
};

/// Which command a CMD_ACK answers.
enum class CommandKind : std::uint8_t { Mode = 0, Path = 1, Param = 2 };

/// Outcome of a command, echoed in CMD_ACK.
enum class AckResult : std::uint8_t {
  Accepted = 0,
  RejectedInMode = 1,   ///< not allowed in the current mode
  UnknownId = 2,        ///< no such path or parameter
  ValueOutOfRange = 3,  ///< the value is outside the parameter's bounds
};

/// Why the node is in ABORT (NODE_ABORT.reason): the operator, or the monitor that tripped.
enum class AbortReason : std::uint8_t {
  None = 0,
  Operator = 1,        ///< CMD_MODE ABORT
  CrossTrack = 2,      ///< |cross-track| above its limit for longer than its time
  NoProgress = 3,      ///< the path progress grew less than its minimum over its window
  Depth = 4,           ///< deeper than the maximum depth
  OperatingBox = 5,    ///< outside the north/east box
  Attitude = 6,        ///< |roll| or |pitch| beyond its limit
  MissionTime = 7,     ///< RUN lasted longer than the mission time
  NavigationLost = 8,  ///< failsafe (navigation lost) lasted longer than its limit
  MissionWindow = 9,   ///< the mission's window could not move on (mission_window.hpp)
};

/// Which way up the node flies in ABORT (NODE_ABORT.ascent).
enum class AscentPhase : std::uint8_t {
  Controlled = 0,  ///< with navigation: pitch and heading held, propellers at the ascent rpm
  OpenLoop = 1,    ///< without navigation: fixed rpm and stern plane on a timer
  Surface = 2,     ///< within the surface depth (or the timer ran out): everything off
};

/// What a *_FRESHNESS frame says (docs/security.md, "Freshness").
enum class FreshnessKind : std::uint8_t {
  Sync = 0,     ///< value: this group's own full freshness value
  Request = 1,  ///< value: the receiver asks the peer's stream to continue above it
};

/// The authenticated streams: one per seal, in the table's order of seals.
enum class Stream : std::uint8_t { Cmd = 0, Nav = 1, Node = 2 };

/// Bits of NODE_STATUS.fault_bits. The node owns their meaning; these are the assignments.
namespace fault {
inline constexpr std::uint8_t kNavStale = 1u << 0;       ///< navigation older than allowed
inline constexpr std::uint8_t kNavInvalid = 1u << 1;     ///< a nav frame says valid = 0
inline constexpr std::uint8_t kRxErrors = 1u << 2;       ///< frames rejected since last status
inline constexpr std::uint8_t kOverrun = 1u << 3;        ///< a tick missed its deadline
inline constexpr std::uint8_t kBusOff = 1u << 4;         ///< the CAN controller went bus-off
inline constexpr std::uint8_t kTxFailed = 1u << 5;       ///< a frame could not be sent
inline constexpr std::uint8_t kActuatorLimit = 1u << 6;  ///< a command was saturated
inline constexpr std::uint8_t kFailsafe = 1u << 7;       ///< failsafe outputs are active
}  // namespace fault

}  // namespace auv::protocol
