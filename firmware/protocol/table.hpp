// The message table: every CAN message and signal of the AUV bus, in one place.
//
// Everything else derives from it: the typed codec (codec.hpp), the receive checks
// (rx_checker.hpp) and the DBC (host_sim/tools/auv-dbc -> docs/auv.dbc). table_checks.cpp
// proves at compile time that it is consistent (ids, names, bit layout, ranges).
//
// Every frame starts with the E2E header (kHeaderSignals): byte 0 the CRC, the low nibble of
// byte 1 the rolling counter; payload signals start at bit 12. Every message belongs to the
// group of one seal (Message::sealed_by): a receiver acts on a frame only once the seal of
// its group has vouched for it (seal.hpp, rx_checker.hpp). Scaling choices and their reasons
// are in docs/protocol.md.
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <span>
#include <string_view>

#include "firmware/protocol/enums.hpp"
#include "firmware/protocol/spec.hpp"

namespace auv::protocol {

/// Goes into every frame's data id (so into every CRC): peers of different versions reject
/// each other's frames as bad CRC instead of misreading them.
inline constexpr std::uint8_t kProtocolVersion = 7;

namespace ids {
inline constexpr std::uint16_t kCmdMode = 0x040;
inline constexpr std::uint16_t kCmdPath = 0x041;
inline constexpr std::uint16_t kCmdParam = 0x042;
inline constexpr std::uint16_t kCmdSeal = 0x043;
inline constexpr std::uint16_t kCmdFreshness = 0x044;
inline constexpr std::uint16_t kCmdAck = 0x048;
inline constexpr std::uint16_t kSync = 0x080;
inline constexpr std::uint16_t kActCommand = 0x100;
inline constexpr std::uint16_t kNavPosition = 0x110;
inline constexpr std::uint16_t kNavDepth = 0x111;
inline constexpr std::uint16_t kNavAttitude = 0x112;
inline constexpr std::uint16_t kNavBodyVelocity = 0x113;
inline constexpr std::uint16_t kNavBodyRates = 0x114;
inline constexpr std::uint16_t kNavGroundVelocity = 0x115;
inline constexpr std::uint16_t kNavSeal = 0x116;
inline constexpr std::uint16_t kNavOrigin = 0x117;
inline constexpr std::uint16_t kNavFreshness = 0x118;
inline constexpr std::uint16_t kNodeStatus = 0x200;
inline constexpr std::uint16_t kNodeRxErrors = 0x201;
inline constexpr std::uint16_t kNodeRxContent = 0x202;
inline constexpr std::uint16_t kNodeRxSequence = 0x203;
inline constexpr std::uint16_t kNodeAbort = 0x204;
inline constexpr std::uint16_t kNodeHealth = 0x205;
inline constexpr std::uint16_t kNodeFreshness = 0x206;
inline constexpr std::uint16_t kTlmTracking = 0x300;
inline constexpr std::uint16_t kTlmAdaptive = 0x301;
inline constexpr std::uint16_t kTlmSteering = 0x302;
inline constexpr std::uint16_t kTlmGuidance = 0x303;
inline constexpr std::uint16_t kTlmHeading = 0x304;
inline constexpr std::uint16_t kTlmControl = 0x305;
/// After the telemetry, so that it is NODE_SEAL's last member and no member moved.
inline constexpr std::uint16_t kNodeAuth = 0x306;
inline constexpr std::uint16_t kNodeSeal = 0x307;
}  // namespace ids

namespace table_detail {

constexpr Signal scaled(std::string_view name, std::uint8_t start, std::uint8_t length,
                        SignalKind kind, double factor, double offset, double min, double max,
                        std::string_view unit, std::string_view comment) {
  return with_raw_range(
      Signal{name, start, length, kind, factor, offset, min, max, unit, comment, {}});
}

constexpr Signal flag(std::string_view name, std::uint8_t bit, std::string_view comment) {
  return with_raw_range(Signal{name, bit, 1, SignalKind::Unsigned, 1, 0, 0, 1, "", comment, {}});
}

/// An unsigned integer; valid raw range [min, max].
constexpr Signal integer(std::string_view name, std::uint8_t start, std::uint8_t length, double min,
                         double max, std::string_view unit, std::string_view comment,
                         std::span<const ValueName> values = {}) {
  return with_raw_range(
      Signal{name, start, length, SignalKind::Unsigned, 1, 0, min, max, unit, comment, values});
}

constexpr Signal float32(std::string_view name, std::uint8_t start, std::string_view comment) {
  constexpr double kFloatMax = static_cast<double>(std::numeric_limits<float>::max());
  return Signal{name, start, 32, SignalKind::Float32, 1, 0, -kFloatMax, kFloatMax, "", comment, {}};
}

/// The three signals of a seal: the freshness value's bits 4..7 (bits 0..3 are the E2E
/// counter), which members are in its group, and the group's tag (docs/security.md).
constexpr std::array<Signal, 3> seal_signals(std::uint8_t member_count) {
  return {integer("freshness", 12, 4, 0, 15, "",
                  "Bits 4..7 of the stream's 32-bit freshness value (bits 0..3: the counter)"),
          integer("members", 16, 16, 1, static_cast<double>((1u << member_count) - 1u), "",
                  "Bit i: the group holds a frame of the seal's i-th member (ascending id)"),
          integer("tag", 32, 32, 0, 4294967295.0, "",
                  "AES-128-CMAC, first 4 bytes, of the stream's full freshness value (4 bytes, "
                  "low first), the seal's data id and bytes 1..3, then each member frame of "
                  "the group in ascending id: its data id and bytes 0..DLC-1")};
}

/// The signals of a *_FRESHNESS frame: a sync of the group's value, or a request.
constexpr std::array<Signal, 3> freshness_signals(std::span<const ValueName> kinds,
                                                  std::span<const ValueName> streams) {
  return {
      integer("kind", 12, 2, 0, 1, "",
              "SYNC: value is this group's own; REQUEST: continue "
              "the named stream above value",
              kinds),
      integer("stream", 14, 2, 0, 2, "", "The stream a REQUEST asks (a SYNC: its own)", streams),
      integer("value", 16, 32, 0, 4294967295.0, "", "A freshness value")};
}

constexpr SignalKind kS = SignalKind::Signed;
constexpr SignalKind kU = SignalKind::Unsigned;

}  // namespace table_detail

// ---- E2E header, the same in every frame ----------------------------------------------
inline constexpr auto kHeaderSignals = std::to_array<Signal>({
    table_detail::integer("crc", 0, 8, 0, 255, "",
                          "CRC-8 SAE J1850 as in AUTOSAR E2E profile 1: init 0x00, no final "
                          "xor, over data id (0x1000 * version + CAN id, low byte first) and "
                          "bytes 1..DLC-1"),
    table_detail::integer("counter", 8, 4, 0, 15, "",
                          "Rolling counter of the frame's group: the same in every frame of "
                          "one group and its seal, +1 per group, 15 wraps to 0"),
});
inline constexpr std::uint8_t kPayloadStartBit = 12;

// ---- enumerations -------------------------------------------------------------------
inline constexpr auto kNodeModeNames =
    std::to_array<ValueName>({{0, "BOOT"}, {1, "IDLE"}, {2, "RUN"}, {3, "ABORT"}, {4, "FAILSAFE"}});
inline constexpr auto kModeRequestNames =
    std::to_array<ValueName>({{1, "IDLE"}, {2, "RUN"}, {3, "ABORT"}});
inline constexpr auto kPathSwitchNames =
    std::to_array<ValueName>({{0, "AT_ONCE"}, {1, "SEGMENT_END"}});
inline constexpr auto kCommandKindNames =
    std::to_array<ValueName>({{0, "MODE"}, {1, "PATH"}, {2, "PARAM"}});
inline constexpr auto kAbortReasonNames = std::to_array<ValueName>({{0, "NONE"},
                                                                    {1, "OPERATOR"},
                                                                    {2, "CROSS_TRACK"},
                                                                    {3, "NO_PROGRESS"},
                                                                    {4, "DEPTH"},
                                                                    {5, "OPERATING_BOX"},
                                                                    {6, "ATTITUDE"},
                                                                    {7, "MISSION_TIME"},
                                                                    {8, "NAVIGATION_LOST"},
                                                                    {9, "MISSION_WINDOW"}});
inline constexpr auto kAscentPhaseNames =
    std::to_array<ValueName>({{0, "CONTROLLED"}, {1, "OPEN_LOOP"}, {2, "SURFACE"}});
inline constexpr auto kFreshnessKindNames = std::to_array<ValueName>({{0, "SYNC"}, {1, "REQUEST"}});
inline constexpr auto kStreamNames =
    std::to_array<ValueName>({{0, "CMD"}, {1, "NAV"}, {2, "NODE"}});
inline constexpr auto kAckResultNames = std::to_array<ValueName>(
    {{0, "ACCEPTED"}, {1, "REJECTED_IN_MODE"}, {2, "UNKNOWN_ID"}, {3, "VALUE_OUT_OF_RANGE"}});

// ---- signals, per message, ascending start bit ------------------------------------------
// clang-format off
namespace table_detail {

inline constexpr auto kCmdMode = std::to_array<Signal>({
    integer("mode", 16, 8, 1, 3, "", "Requested mode", kModeRequestNames),
});
inline constexpr auto kCmdPath = std::to_array<Signal>({
    integer("path_id", 16, 8, 0, 255, "", "Path to follow: on the next run (IDLE), or instead of the flown one (RUN)"),
    integer("switch", 24, 8, 0, 1, "", "In RUN: when the path takes the flown one's place", kPathSwitchNames),
});
inline constexpr auto kCmdParam = std::to_array<Signal>({
    integer("param_id", 16, 8, 0, 255, "", "Parameter number (node's parameter list)"),
    float32("value", 24, "New value, in the parameter's own unit"),
});
inline constexpr auto kCmdSeal = seal_signals(4);
inline constexpr auto kFreshness = freshness_signals(kFreshnessKindNames, kStreamNames);
inline constexpr auto kCmdAck = std::to_array<Signal>({
    integer("result", 12, 4, 0, 3, "", "Outcome of the command", kAckResultNames),
    integer("command", 16, 4, 0, 2, "", "Which command is answered", kCommandKindNames),
    integer("command_counter", 20, 4, 0, 15, "", "Counter of the answered command frame"),
    integer("argument", 24, 8, 0, 255, "", "Echo: requested mode, path id or param id"),
    float32("value", 32, "Echo: parameter value as applied (0 for mode and path)"),
});
inline constexpr auto kSync = std::to_array<Signal>({
    integer("tick", 16, 32, 0, 4294967295.0, "", "Lockstep tick number; the node steps once per SYNC"),
});
inline constexpr auto kNavSeal = seal_signals(9);
inline constexpr auto kActCommand = std::to_array<Signal>({
    scaled("port_rpm",        12, 13, kS, 1,    0, -4000, 4000, "rpm", "Port propeller speed"),
    scaled("starboard_rpm",   25, 13, kS, 1,    0, -4000, 4000, "rpm", "Starboard propeller speed"),
    scaled("rudder_rad",      38, 13, kS, 2e-4, 0, -0.8,  0.8,  "rad", "Rudder angle"),
    scaled("stern_plane_rad", 51, 13, kS, 2e-4, 0, -0.8,  0.8,  "rad", "Stern plane angle"),
});
inline constexpr auto kNavPosition = std::to_array<Signal>({
    flag("valid", 12, "1: the navigation solution is usable"),
    scaled("north_m", 16, 24, kS, 0.001, 0, -8388.607, 8388.607, "m", "North of NAV_ORIGIN's grid point"),
    scaled("east_m",  40, 24, kS, 0.001, 0, -8388.607, 8388.607, "m", "East of NAV_ORIGIN's grid point"),
});
inline constexpr auto kNavDepth = std::to_array<Signal>({
    flag("valid", 12, "1: the depth is usable"),
    scaled("depth_m", 16, 24, kU, 0.001, -10, -10, 11000, "m", "Depth below the surface (down positive)"),
});
inline constexpr auto kNavAttitude = std::to_array<Signal>({
    flag("valid", 12, "1: the attitude is usable"),
    scaled("roll_rad",  16, 16, kS, 1e-4, 0, -3.1416, 3.1416, "rad", "Roll phi in (-pi, pi]"),
    scaled("pitch_rad", 32, 16, kS, 1e-4, 0, -1.5708, 1.5708, "rad", "Pitch theta, nose up positive"),
    scaled("yaw_rad",   48, 16, kS, 1e-4, 0, -3.1416, 3.1416, "rad", "Yaw psi from north, clockwise, in (-pi, pi]"),
});
inline constexpr auto kNavBodyVelocity = std::to_array<Signal>({
    flag("valid", 12, "1: the body velocity is usable"),
    scaled("u_mps", 16, 16, kS, 0.001, 0, -32.767, 32.767, "m/s", "Surge, through the water"),
    scaled("v_mps", 32, 16, kS, 0.001, 0, -32.767, 32.767, "m/s", "Sway, through the water"),
    scaled("w_mps", 48, 16, kS, 0.001, 0, -32.767, 32.767, "m/s", "Heave, through the water"),
});
inline constexpr auto kNavBodyRates = std::to_array<Signal>({
    flag("valid", 12, "1: the body rates are usable"),
    scaled("p_rps", 16, 16, kS, 1e-4, 0, -3.2767, 3.2767, "rad/s", "Roll rate"),
    scaled("q_rps", 32, 16, kS, 1e-4, 0, -3.2767, 3.2767, "rad/s", "Pitch rate"),
    scaled("r_rps", 48, 16, kS, 1e-4, 0, -3.2767, 3.2767, "rad/s", "Yaw rate"),
});
inline constexpr auto kNavGroundVelocity = std::to_array<Signal>({
    flag("valid", 12, "1: the velocity over ground is usable"),
    scaled("north_mps", 16, 16, kS, 0.001, 0, -32.767, 32.767, "m/s", "Velocity over ground, north"),
    scaled("east_mps",  32, 16, kS, 0.001, 0, -32.767, 32.767, "m/s", "Velocity over ground, east"),
    scaled("down_mps",  48, 16, kS, 0.001, 0, -32.767, 32.767, "m/s", "Velocity over ground, down"),
});
inline constexpr auto kNavOrigin = std::to_array<Signal>({
    flag("valid", 12, "1: the origin is usable"),
    scaled("north_km", 16, 16, kS, 1, 0, -32767, 32767, "km", "North of the mission origin: the point of the 1 km grid NAV_POSITION is relative to"),
    scaled("east_km",  32, 16, kS, 1, 0, -32767, 32767, "km", "East of the mission origin"),
});
inline constexpr auto kNodeStatus = std::to_array<Signal>({
    integer("mode",              12, 4,  0, 4,     "",   "Node mode", kNodeModeNames),
    integer("fault_bits",        16, 8,  0, 255,   "",   "Fault bits, see docs/protocol.md"),
    integer("cycle_time_us",     24, 16, 0, 65535, "us", "Duration of the last tick (saturates)"),
    integer("max_cycle_time_us", 40, 16, 0, 65535, "us", "Longest tick since start (saturates)"),
    integer("overruns",          56, 8,  0, 255,   "",   "Ticks that missed their deadline (saturates)"),
});
inline constexpr auto kNodeRxErrors = std::to_array<Signal>({
    integer("unknown_id", 16, 16, 0, 65535, "", "Frames with an id not in the table (modulo 65536)"),
    integer("wrong_dlc",  32, 16, 0, 65535, "", "Frames rejected for their length (modulo 65536)"),
    integer("bad_crc",    48, 16, 0, 65535, "", "Frames rejected for their E2E CRC (modulo 65536)"),
});
inline constexpr auto kNodeRxContent = std::to_array<Signal>({
    integer("out_of_range", 16, 16, 0, 65535, "", "Frames rejected for a raw value out of range (modulo 65536)"),
    integer("unsealed",     32, 16, 0, 65535, "", "Frames no seal vouched for, dropped (modulo 65536)"),
    integer("bad_seal",     48, 16, 0, 65535, "", "Seals that matched no group of received frames (modulo 65536)"),
});
inline constexpr auto kNodeRxSequence = std::to_array<Signal>({
    integer("repeated_counter", 16, 16, 0, 65535, "", "Frames rejected as repeats (modulo 65536)"),
    integer("skipped_counter",  32, 16, 0, 65535, "", "Seals rejected for a counter jump (modulo 65536)"),
    integer("accepted",         48, 16, 0, 65535, "", "Frames accepted (modulo 65536)"),
});
inline constexpr auto kNodeAbort = std::to_array<Signal>({
    integer("reason", 16, 4, 0, 9, "", "Why the node is in ABORT", kAbortReasonNames),
    integer("ascent", 20, 2, 0, 2, "", "Which way up it flies", kAscentPhaseNames),
});
inline constexpr auto kNodeHealth = std::to_array<Signal>({
    integer("missions_stored",     16, 8,  0, 255,   "", "Missions checked and stored (modulo 256)"),
    integer("missions_refused",    24, 8,  0, 255,   "", "Missions refused by the check (modulo 256)"),
    integer("transfers_dropped",   32, 8,  0, 255,   "", "Mission transfers dropped: sequence, timeout, overflow, interrupted (modulo 256)"),
    integer("frames_ignored",      40, 8,  0, 255,   "", "Frames of the mission link's id it could not use (modulo 256)"),
    integer("contract_violations", 48, 16, 0, 65535, "", "Broken contracts, programming errors found at run time (modulo 65536)"),
});
inline constexpr auto kNodeAuth = std::to_array<Signal>({
    integer("requests_forged",      16, 16, 0, 65535, "", "Transfer requests whose tag did not hold, no answer (modulo 65536)"),
    integer("requests_stale",       32, 16, 0, 65535, "", "Transfer requests with a freshness value taken before: replays (modulo 65536)"),
    integer("requests_unknown_key", 48, 16, 0, 65535, "", "Transfer requests under another key id than the node's (modulo 65536)"),
});
inline constexpr auto kTlmTracking = std::to_array<Signal>({
    scaled("cross_track_m",    12, 18, kS, 0.001, 0, -131.071, 131.071, "m",   "Signed cross-track error e_y (> 0: starboard of the path)"),
    scaled("vertical_track_m", 30, 17, kS, 0.001, 0, -65.535,  65.535,  "m",   "Signed vertical-track error z - z_d"),
    scaled("speed_error_mps",  47, 17, kS, 1e-4,  0, -6.5535,  6.5535,  "m/s", "Surge speed error u - u_d"),
});
inline constexpr auto kTlmAdaptive = std::to_array<Signal>({
    scaled("speed_weight_norm",  16, 16, kU, 1e-4, 0, 0, 6.5535, "", "|W| of the speed controller's network"),
    scaled("diving_w1_norm",     32, 16, kU, 1e-4, 0, 0, 6.5535, "", "|W1| of the diving controller's first network"),
    scaled("diving_w2_norm",     48, 16, kU, 1e-4, 0, 0, 6.5535, "", "|W2| of the diving controller's second network"),
});
inline constexpr auto kTlmSteering = std::to_array<Signal>({
    scaled("b_hat",                16, 32, kS, 1e-7, 0, -200, 200,  "1/s^2", "Steering: adaptive rudder effectiveness estimate"),
    scaled("steering_weight_norm", 48, 16, kU, 1e-4, 0, 0, 6.5535, "",      "|W| of the steering controller's network"),
});
inline constexpr auto kTlmGuidance = std::to_array<Signal>({
    flag("complete", 12, "1: the end of the path was reached"),
    scaled("progress_m",      13, 27, kU, 0.01,  -1000, -1000, 1341177.27, "m", "Progress along the path (horizontal arc length), from 1 km before its start to 1,341 km"),
    scaled("depth_desired_m", 40, 24, kU, 0.001, -10, -10,       11000,    "m", "Desired depth z_d at the closest path point"),
});
inline constexpr auto kTlmHeading = std::to_array<Signal>({
    scaled("course_desired_rad",  16, 16, kS, 1e-4, 0, -3.1416, 3.1416, "rad", "LOS desired course chi_d"),
    scaled("heading_desired_rad", 32, 16, kS, 1e-4, 0, -3.1416, 3.1416, "rad", "Desired heading psi_d = chi_d - crab"),
    scaled("heading_ref_rad",     48, 16, kS, 1e-4, 0, -3.1416, 3.1416, "rad", "Heading reference psi_ref (reference model output)"),
});
inline constexpr auto kTlmControl = std::to_array<Signal>({
    flag("port_saturated",        12, "1: port rpm was limited this tick"),
    flag("starboard_saturated",   13, "1: starboard rpm was limited this tick"),
    flag("rudder_saturated",      14, "1: rudder was limited this tick"),
    flag("stern_plane_saturated", 15, "1: stern plane was limited this tick"),
    scaled("thrust_n",          16, 16, kS, 0.1,   0, -3276.7, 3276.7, "N",   "Total thrust the speed law asks for"),
    scaled("pitch_command_rad", 32, 16, kS, 1e-4,  0, -1.5708, 1.5708, "rad", "Pitch command of the diving law"),
    scaled("surge_ref_mps",     48, 16, kS, 0.001, 0, -32.767, 32.767, "m/s", "Surge reference u_d"),
});

inline constexpr auto kNodeSeal = seal_signals(16);

}  // namespace table_detail
// clang-format on

// ---- messages, ascending id -----------------------------------------------------------
inline constexpr auto kMessages = std::to_array<Message>({
    {ids::kCmdMode, "CMD_MODE", 3, Node::Sim, Node::Autopilot, 0, table_detail::kCmdMode,
     "Operator: change mode (idle, run, abort); answered by CMD_ACK", ids::kCmdSeal},
    {ids::kCmdPath, "CMD_PATH", 4, Node::Sim, Node::Autopilot, 0, table_detail::kCmdPath,
     "Operator: choose the path, or switch the flown one; answered by CMD_ACK", ids::kCmdSeal},
    {ids::kCmdParam, "CMD_PARAM", 7, Node::Sim, Node::Autopilot, 0, table_detail::kCmdParam,
     "Operator: set one parameter; answered by CMD_ACK", ids::kCmdSeal},
    {ids::kCmdSeal, "CMD_SEAL", 8, Node::Sim, Node::Autopilot, 0, table_detail::kCmdSeal,
     "Operator: seal of the commands sent since the last CMD_SEAL; they act when it matches",
     kIsSeal},
    {ids::kCmdFreshness, "CMD_FRESHNESS", 6, Node::Sim, Node::Autopilot, 0,
     table_detail::kFreshness, "Operator: a sync of the command stream, or a request",
     ids::kCmdSeal},
    {ids::kCmdAck, "CMD_ACK", 8, Node::Autopilot, Node::Sim, 0, table_detail::kCmdAck,
     "Answer to one CMD_* frame", ids::kNodeSeal},
    {ids::kSync, "SYNC", 6, Node::Sim, Node::Autopilot, 100, table_detail::kSync,
     "Lockstep tick; in lockstep mode it drives the node's 10 Hz step", ids::kNavSeal},
    {ids::kActCommand, "ACT_COMMAND", 8, Node::Autopilot, Node::Sim, 100, table_detail::kActCommand,
     "Propeller and fin commands, after saturation and rate limits", ids::kNodeSeal},
    {ids::kNavPosition, "NAV_POSITION", 8, Node::Sim, Node::Autopilot, 100,
     table_detail::kNavPosition, "Horizontal position relative to NAV_ORIGIN, NED", ids::kNavSeal},
    {ids::kNavDepth, "NAV_DEPTH", 5, Node::Sim, Node::Autopilot, 100, table_detail::kNavDepth,
     "Depth", ids::kNavSeal},
    {ids::kNavAttitude, "NAV_ATTITUDE", 8, Node::Sim, Node::Autopilot, 100,
     table_detail::kNavAttitude, "Euler angles (ZYX)", ids::kNavSeal},
    {ids::kNavBodyVelocity, "NAV_BODY_VELOCITY", 8, Node::Sim, Node::Autopilot, 100,
     table_detail::kNavBodyVelocity, "Velocity through the water in body axes", ids::kNavSeal},
    {ids::kNavBodyRates, "NAV_BODY_RATES", 8, Node::Sim, Node::Autopilot, 100,
     table_detail::kNavBodyRates, "Angular rates in body axes", ids::kNavSeal},
    {ids::kNavGroundVelocity, "NAV_GROUND_VELOCITY", 8, Node::Sim, Node::Autopilot, 100,
     table_detail::kNavGroundVelocity, "Velocity over ground in NED axes (gives the crab angle)",
     ids::kNavSeal},
    {ids::kNavSeal, "NAV_SEAL", 8, Node::Sim, Node::Autopilot, 100, table_detail::kNavSeal,
     "Seal of the navigation set (and, in lockstep, the SYNC) sent since the last NAV_SEAL",
     kIsSeal},
    {ids::kNavOrigin, "NAV_ORIGIN", 6, Node::Sim, Node::Autopilot, 100, table_detail::kNavOrigin,
     "The 1 km grid point of mission coordinates NAV_POSITION is relative to", ids::kNavSeal},
    {ids::kNavFreshness, "NAV_FRESHNESS", 6, Node::Sim, Node::Autopilot, 0,
     table_detail::kFreshness, "A sync of the navigation stream, or a request", ids::kNavSeal},
    {ids::kNodeStatus, "NODE_STATUS", 8, Node::Autopilot, Node::Sim, 100, table_detail::kNodeStatus,
     "Heartbeat: mode, faults, cycle time", ids::kNodeSeal},
    {ids::kNodeRxErrors, "NODE_RX_ERRORS", 8, Node::Autopilot, Node::Sim, 1000,
     table_detail::kNodeRxErrors, "Receive side: frames refused by their own checks, since start",
     ids::kNodeSeal},
    {ids::kNodeRxContent, "NODE_RX_CONTENT", 8, Node::Autopilot, Node::Sim, 1000,
     table_detail::kNodeRxContent,
     "Receive side: frames refused for their content or seal, since start", ids::kNodeSeal},
    {ids::kNodeRxSequence, "NODE_RX_SEQUENCE", 8, Node::Autopilot, Node::Sim, 1000,
     table_detail::kNodeRxSequence,
     "Receive side: counter sequence and accepted frames, since start", ids::kNodeSeal},
    {ids::kNodeAbort, "NODE_ABORT", 3, Node::Autopilot, Node::Sim, 0, table_detail::kNodeAbort,
     "In ABORT, every tick before NODE_STATUS: the reason and the ascent", ids::kNodeSeal},
    {ids::kNodeHealth, "NODE_HEALTH", 8, Node::Autopilot, Node::Sim, 1000,
     table_detail::kNodeHealth, "The mission link's counters and the broken contracts, since start",
     ids::kNodeSeal},
    {ids::kNodeFreshness, "NODE_FRESHNESS", 6, Node::Autopilot, Node::Sim, 0,
     table_detail::kFreshness, "A sync of the node's stream, or a request", ids::kNodeSeal},
    {ids::kTlmTracking, "TLM_TRACKING", 8, Node::Autopilot, Node::Sim, 100,
     table_detail::kTlmTracking, "Path-following errors", ids::kNodeSeal},
    {ids::kTlmAdaptive, "TLM_ADAPTIVE", 8, Node::Autopilot, Node::Sim, 100,
     table_detail::kTlmAdaptive, "Weight norms of the speed and diving networks", ids::kNodeSeal},
    {ids::kTlmSteering, "TLM_STEERING", 8, Node::Autopilot, Node::Sim, 100,
     table_detail::kTlmSteering, "Steering controller's adaptive gain and weight norm",
     ids::kNodeSeal},
    {ids::kTlmGuidance, "TLM_GUIDANCE", 8, Node::Autopilot, Node::Sim, 100,
     table_detail::kTlmGuidance, "Path progress, completion and desired depth", ids::kNodeSeal},
    {ids::kTlmHeading, "TLM_HEADING", 8, Node::Autopilot, Node::Sim, 100, table_detail::kTlmHeading,
     "Guidance angles: desired course, desired heading, reference", ids::kNodeSeal},
    {ids::kTlmControl, "TLM_CONTROL", 8, Node::Autopilot, Node::Sim, 100, table_detail::kTlmControl,
     "Control-law outputs and actuator saturation", ids::kNodeSeal},
    {ids::kNodeAuth, "NODE_AUTH", 8, Node::Autopilot, Node::Sim, 1000, table_detail::kNodeAuth,
     "The mission transfer's refused requests, since start", ids::kNodeSeal},
    {ids::kNodeSeal, "NODE_SEAL", 8, Node::Autopilot, Node::Sim, 100, table_detail::kNodeSeal,
     "Seal of everything the autopilot sent since the last NODE_SEAL (a tick, or an ack)", kIsSeal},
});

inline constexpr std::size_t kMessageCount = kMessages.size();

/// The ids alone, in table order: what a search by id reads at run time, so that a node's
/// image holds 2 bytes a message for it, not the descriptions (layout.hpp).
inline constexpr std::array<std::uint16_t, kMessageCount> kMessageIds = [] {
  std::array<std::uint16_t, kMessageCount> ids{};
  for (std::size_t i = 0; i < kMessageCount; ++i) {
    ids[i] = kMessages[i].id;
  }
  return ids;
}();

/// Position of id in kMessages, or kMessageCount when the id is not in the table.
[[nodiscard]] constexpr std::size_t message_index(std::uint32_t id) {
  for (std::size_t i = 0; i < kMessageCount; ++i) {
    if (kMessageIds[i] == id) {
      return i;
    }
  }
  return kMessageCount;
}

/// The table entry of id, or nullptr. For the host's tools and compile-time checks: the
/// nodes read layout.hpp's layouts, which hold no names, comments or doubles.
[[nodiscard]] constexpr const Message* find_message(std::uint32_t id) {
  const std::size_t index = message_index(id);
  return index < kMessageCount ? &kMessages[index] : nullptr;
}

}  // namespace auv::protocol
