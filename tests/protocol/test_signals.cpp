// Every signal of every message: encode at its minimum, its maximum and one resolution step
// above the minimum; the raw field (read bit by bit at the position docs/protocol.md gives)
// must be the hand-computed raw value, and decode must give the value back.
#include <CppUTest/TestHarness.h>

#include <cstdint>
#include <limits>
#include <type_traits>

#include "firmware/protocol/codec.hpp"
#include "firmware/protocol/messages.hpp"
#include "tests/protocol/reference.hpp"
#include "tests/protocol/test_support.hpp"

using namespace auv::protocol;

namespace {

struct Field {
  unsigned start;
  unsigned length;
  bool is_signed;
};

/// Sets one field of an otherwise default message, encodes, and checks raw and round trip.
/// tolerance: how far the decoded value may be from value (below half a step).
template <class M, class T>
void check(T M::*member, T value, Field field, std::int64_t expected_raw, double tolerance = 0) {
  M message{};
  message.*member = value;
  const Encoded encoded = encode(message, 9);
  CHECK_FALSE(encoded.saturated());
  LONGS_EQUAL(M::kId, encoded.frame.id);
  const std::int64_t raw =
      reference::field(encoded.frame, field.start, field.length, field.is_signed);
  CHECK_EQUAL(expected_raw, raw);
  const Decoded<M> decoded = decode<M>(encoded.frame);
  CHECK_EQUAL(RxStatus::kOk, decoded.status);
  LONGS_EQUAL(9, decoded.counter);
  if constexpr (std::is_floating_point_v<T>) {
    DOUBLES_EQUAL(static_cast<double>(value), static_cast<double>(decoded.message.*member),
                  tolerance);
  } else {
    CHECK(value == decoded.message.*member);
  }
}

constexpr Field kValid{12, 1, false};

}  // namespace

TEST_GROUP(Signals){};

TEST(Signals, SyncTickCoversFullUint32) {
  constexpr Field tick{16, 32, false};
  check(&Sync::tick, std::uint32_t{0}, tick, 0);
  check(&Sync::tick, std::uint32_t{4294967295u}, tick, 4294967295);
  check(&Sync::tick, std::uint32_t{1}, tick, 1);
}

TEST(Signals, NavPositionMillimetresOverPlusMinus8388m) {
  constexpr Field north{16, 24, true};
  constexpr Field east{40, 24, true};
  check(&NavPosition::valid, true, kValid, 1);
  // 1 mm per raw step: -8388.607 m -> -8388607.
  check(&NavPosition::north_m, -8388.607f, north, -8388607, 5e-4);
  check(&NavPosition::north_m, 8388.607f, north, 8388607, 5e-4);
  check(&NavPosition::north_m, -8388.606f, north, -8388606, 5e-4);
  check(&NavPosition::east_m, -8388.607f, east, -8388607, 5e-4);
  check(&NavPosition::east_m, 8388.607f, east, 8388607, 5e-4);
  check(&NavPosition::east_m, -8388.606f, east, -8388606, 5e-4);
}

TEST(Signals, NavOriginWholeKilometresOverPlusMinus32767km) {
  constexpr Field north{16, 16, true};
  constexpr Field east{32, 16, true};
  check(&NavOrigin::valid, true, kValid, 1);
  check(&NavOrigin::north_km, -32767.0f, north, -32767);
  check(&NavOrigin::north_km, 1000.0f, north, 1000);
  check(&NavOrigin::east_km, 32767.0f, east, 32767);
  check(&NavOrigin::east_km, -1.0f, east, -1);
}

TEST(Signals, NavDepthMillimetresWithTenMetreOffset) {
  constexpr Field depth{16, 24, false};
  check(&NavDepth::valid, true, kValid, 1);
  // raw = (depth + 10 m) / 1 mm.
  check(&NavDepth::depth_m, -10.0f, depth, 0, 5e-4);
  check(&NavDepth::depth_m, 11000.0f, depth, 11010000, 5e-4);
  check(&NavDepth::depth_m, -9.999f, depth, 1, 5e-4);
}

TEST(Signals, NavAttitudeTenthOfMilliradian) {
  constexpr Field roll{16, 16, true};
  constexpr Field pitch{32, 16, true};
  constexpr Field yaw{48, 16, true};
  check(&NavAttitude::valid, true, kValid, 1);
  check(&NavAttitude::roll_rad, -3.1416f, roll, -31416, 5e-5);
  check(&NavAttitude::roll_rad, 3.1416f, roll, 31416, 5e-5);
  check(&NavAttitude::roll_rad, -3.1415f, roll, -31415, 5e-5);
  check(&NavAttitude::pitch_rad, -1.5708f, pitch, -15708, 5e-5);
  check(&NavAttitude::pitch_rad, 1.5708f, pitch, 15708, 5e-5);
  check(&NavAttitude::pitch_rad, -1.5707f, pitch, -15707, 5e-5);
  check(&NavAttitude::yaw_rad, -3.1416f, yaw, -31416, 5e-5);
  check(&NavAttitude::yaw_rad, 3.1416f, yaw, 31416, 5e-5);
  check(&NavAttitude::yaw_rad, -3.1415f, yaw, -31415, 5e-5);
}

TEST(Signals, NavBodyVelocityMillimetrePerSecond) {
  constexpr Field u{16, 16, true};
  constexpr Field v{32, 16, true};
  constexpr Field w{48, 16, true};
  check(&NavBodyVelocity::valid, true, kValid, 1);
  check(&NavBodyVelocity::u_mps, -32.767f, u, -32767, 5e-4);
  check(&NavBodyVelocity::u_mps, 32.767f, u, 32767, 5e-4);
  check(&NavBodyVelocity::u_mps, -32.766f, u, -32766, 5e-4);
  check(&NavBodyVelocity::v_mps, -32.767f, v, -32767, 5e-4);
  check(&NavBodyVelocity::v_mps, 32.767f, v, 32767, 5e-4);
  check(&NavBodyVelocity::v_mps, -32.766f, v, -32766, 5e-4);
  check(&NavBodyVelocity::w_mps, -32.767f, w, -32767, 5e-4);
  check(&NavBodyVelocity::w_mps, 32.767f, w, 32767, 5e-4);
  check(&NavBodyVelocity::w_mps, -32.766f, w, -32766, 5e-4);
}

TEST(Signals, NavBodyRatesTenthOfMilliradianPerSecond) {
  constexpr Field p{16, 16, true};
  constexpr Field q{32, 16, true};
  constexpr Field r{48, 16, true};
  check(&NavBodyRates::valid, true, kValid, 1);
  check(&NavBodyRates::p_rps, -3.2767f, p, -32767, 5e-5);
  check(&NavBodyRates::p_rps, 3.2767f, p, 32767, 5e-5);
  check(&NavBodyRates::p_rps, -3.2766f, p, -32766, 5e-5);
  check(&NavBodyRates::q_rps, -3.2767f, q, -32767, 5e-5);
  check(&NavBodyRates::q_rps, 3.2767f, q, 32767, 5e-5);
  check(&NavBodyRates::q_rps, -3.2766f, q, -32766, 5e-5);
  check(&NavBodyRates::r_rps, -3.2767f, r, -32767, 5e-5);
  check(&NavBodyRates::r_rps, 3.2767f, r, 32767, 5e-5);
  check(&NavBodyRates::r_rps, -3.2766f, r, -32766, 5e-5);
}

TEST(Signals, NavGroundVelocityMillimetrePerSecond) {
  constexpr Field north{16, 16, true};
  constexpr Field east{32, 16, true};
  constexpr Field down{48, 16, true};
  check(&NavGroundVelocity::valid, true, kValid, 1);
  check(&NavGroundVelocity::north_mps, -32.767f, north, -32767, 5e-4);
  check(&NavGroundVelocity::north_mps, 32.767f, north, 32767, 5e-4);
  check(&NavGroundVelocity::north_mps, -32.766f, north, -32766, 5e-4);
  check(&NavGroundVelocity::east_mps, -32.767f, east, -32767, 5e-4);
  check(&NavGroundVelocity::east_mps, 32.767f, east, 32767, 5e-4);
  check(&NavGroundVelocity::east_mps, -32.766f, east, -32766, 5e-4);
  check(&NavGroundVelocity::down_mps, -32.767f, down, -32767, 5e-4);
  check(&NavGroundVelocity::down_mps, 32.767f, down, 32767, 5e-4);
  check(&NavGroundVelocity::down_mps, -32.766f, down, -32766, 5e-4);
}

TEST(Signals, ActCommandRpmAndFinAngles) {
  constexpr Field port{12, 13, true};
  constexpr Field starboard{25, 13, true};
  constexpr Field rudder{38, 13, true};
  constexpr Field stern{51, 13, true};
  check(&ActCommand::port_rpm, -4000.0f, port, -4000, 0.5);
  check(&ActCommand::port_rpm, 4000.0f, port, 4000, 0.5);
  check(&ActCommand::port_rpm, -3999.0f, port, -3999, 0.5);
  check(&ActCommand::starboard_rpm, -4000.0f, starboard, -4000, 0.5);
  check(&ActCommand::starboard_rpm, 4000.0f, starboard, 4000, 0.5);
  check(&ActCommand::starboard_rpm, -3999.0f, starboard, -3999, 0.5);
  // 0.2 mrad per step: 0.8 rad -> 4000.
  check(&ActCommand::rudder_rad, -0.8f, rudder, -4000, 1e-4);
  check(&ActCommand::rudder_rad, 0.8f, rudder, 4000, 1e-4);
  check(&ActCommand::rudder_rad, -0.7998f, rudder, -3999, 1e-4);
  check(&ActCommand::stern_plane_rad, -0.8f, stern, -4000, 1e-4);
  check(&ActCommand::stern_plane_rad, 0.8f, stern, 4000, 1e-4);
  check(&ActCommand::stern_plane_rad, -0.7998f, stern, -3999, 1e-4);
}

TEST(Signals, NodeStatusFields) {
  constexpr Field mode{12, 4, false};
  constexpr Field faults{16, 8, false};
  constexpr Field cycle{24, 16, false};
  constexpr Field max_cycle{40, 16, false};
  constexpr Field overruns{56, 8, false};
  check(&NodeStatus::mode, NodeMode::Boot, mode, 0);
  check(&NodeStatus::mode, NodeMode::Failsafe, mode, 4);
  check(&NodeStatus::mode, NodeMode::Idle, mode, 1);
  check(&NodeStatus::fault_bits, std::uint8_t{0}, faults, 0);
  check(&NodeStatus::fault_bits, std::uint8_t{255}, faults, 255);
  check(&NodeStatus::fault_bits, std::uint8_t{1}, faults, 1);
  check(&NodeStatus::cycle_time_us, std::uint32_t{0}, cycle, 0);
  check(&NodeStatus::cycle_time_us, std::uint32_t{65535}, cycle, 65535);
  check(&NodeStatus::cycle_time_us, std::uint32_t{1}, cycle, 1);
  check(&NodeStatus::max_cycle_time_us, std::uint32_t{0}, max_cycle, 0);
  check(&NodeStatus::max_cycle_time_us, std::uint32_t{65535}, max_cycle, 65535);
  check(&NodeStatus::max_cycle_time_us, std::uint32_t{1}, max_cycle, 1);
  check(&NodeStatus::overruns, std::uint32_t{0}, overruns, 0);
  check(&NodeStatus::overruns, std::uint32_t{255}, overruns, 255);
  check(&NodeStatus::overruns, std::uint32_t{1}, overruns, 1);
}

template <class M>
void check_counts(std::uint16_t M::*a, std::uint16_t M::*b, std::uint16_t M::*c) {
  // Three 16-bit counts at bits 16, 32 and 48.
  std::uint16_t M::*const members[] = {a, b, c};
  for (unsigned i = 0; i < 3; ++i) {
    const Field field{16 + 16 * i, 16, false};
    check(members[i], std::uint16_t{0}, field, 0);
    check(members[i], std::uint16_t{65535}, field, 65535);
    check(members[i], std::uint16_t{1}, field, 1);
  }
}

TEST(Signals, NodeRxCountsAre16Bits) {
  check_counts(&NodeRxErrors::unknown_id, &NodeRxErrors::wrong_dlc, &NodeRxErrors::bad_crc);
  check_counts(&NodeRxContent::out_of_range, &NodeRxContent::unsealed, &NodeRxContent::bad_seal);
  check_counts(&NodeRxSequence::repeated_counter, &NodeRxSequence::skipped_counter,
               &NodeRxSequence::accepted);
}

TEST(Signals, SealFreshnessMembersAndTag) {
  constexpr Field freshness{12, 4, false};
  constexpr Field members{16, 16, false};
  constexpr Field tag{32, 32, false};
  check(&NavSeal::freshness, std::uint16_t{0}, freshness, 0);
  check(&NavSeal::freshness, std::uint16_t{15}, freshness, 15);
  check(&NavSeal::members, std::uint16_t{1}, members, 1);
  check(&NavSeal::members, std::uint16_t{511}, members, 511);       // 9 members
  check(&CmdSeal::members, std::uint16_t{15}, members, 15);         // 4
  check(&NodeSeal::members, std::uint16_t{32767}, members, 32767);  // 15
  check(&NodeSeal::tag, std::uint32_t{0}, tag, 0);
  check(&NodeSeal::tag, std::uint32_t{4294967295u}, tag, 4294967295);
  check(&CmdSeal::tag, std::uint32_t{0x1697D06Au}, tag, 0x1697D06A);
}

TEST(Signals, FreshnessKindStreamAndValue) {
  constexpr Field kind{12, 2, false};
  constexpr Field stream{14, 2, false};
  constexpr Field value{16, 32, false};
  check(&NavFreshness::kind, FreshnessKind::Request, kind, 1);
  check(&NodeFreshness::stream, Stream::Node, stream, 2);
  check(&CmdFreshness::value, std::uint32_t{4294967295u}, value, 4294967295);
  check(&NavFreshness::value, std::uint32_t{1}, value, 1);
}

TEST(Signals, TlmTrackingErrorsAtOneMillimetre) {
  constexpr Field cross{12, 18, true};
  constexpr Field vertical{30, 17, true};
  constexpr Field speed{47, 17, true};
  // 1 mm per step: 131.071 m -> 131071 (s18), 65.535 m -> 65535 (s17).
  check(&TlmTracking::cross_track_m, -131.071f, cross, -131071, 5e-4);
  check(&TlmTracking::cross_track_m, 131.071f, cross, 131071, 5e-4);
  check(&TlmTracking::cross_track_m, -131.07f, cross, -131070, 5e-4);
  check(&TlmTracking::vertical_track_m, -65.535f, vertical, -65535, 5e-4);
  check(&TlmTracking::vertical_track_m, 65.535f, vertical, 65535, 5e-4);
  check(&TlmTracking::vertical_track_m, -65.534f, vertical, -65534, 5e-4);
  // 0.1 mm/s per step.
  check(&TlmTracking::speed_error_mps, -6.5535f, speed, -65535, 5e-5);
  check(&TlmTracking::speed_error_mps, 6.5535f, speed, 65535, 5e-5);
  check(&TlmTracking::speed_error_mps, -6.5534f, speed, -65534, 5e-5);
}

TEST(Signals, TlmAdaptiveWeightNorms) {
  constexpr Field speed{16, 16, false};
  constexpr Field w1{32, 16, false};
  constexpr Field w2{48, 16, false};
  check(&TlmAdaptive::speed_weight_norm, 0.0f, speed, 0, 5e-5);
  check(&TlmAdaptive::speed_weight_norm, 6.5535f, speed, 65535, 5e-5);
  check(&TlmAdaptive::speed_weight_norm, 0.0001f, speed, 1, 5e-5);
  check(&TlmAdaptive::diving_w1_norm, 0.0f, w1, 0, 5e-5);
  check(&TlmAdaptive::diving_w1_norm, 6.5535f, w1, 65535, 5e-5);
  check(&TlmAdaptive::diving_w1_norm, 0.0001f, w1, 1, 5e-5);
  check(&TlmAdaptive::diving_w2_norm, 0.0f, w2, 0, 5e-5);
  check(&TlmAdaptive::diving_w2_norm, 6.5535f, w2, 65535, 5e-5);
  check(&TlmAdaptive::diving_w2_norm, 0.0001f, w2, 1, 5e-5);
}

TEST(Signals, TlmSteeringBHatAndWeightNorm) {
  constexpr Field b_hat{16, 32, true};
  check(&TlmSteering::b_hat, -200.0f, b_hat, -2000000000, 5e-8);
  check(&TlmSteering::b_hat, 200.0f, b_hat, 2000000000, 5e-8);
  // One step (1e-7) above the minimum is below float's resolution at 200, so the step is
  // shown at zero, where the float can carry it.
  check(&TlmSteering::b_hat, 1e-7f, b_hat, 1, 5e-8);
  constexpr Field steering{48, 16, false};
  check(&TlmSteering::steering_weight_norm, 0.0f, steering, 0, 5e-5);
  check(&TlmSteering::steering_weight_norm, 6.5535f, steering, 65535, 5e-5);
  check(&TlmSteering::steering_weight_norm, 0.0001f, steering, 1, 5e-5);
}

TEST(Signals, TlmGuidanceProgressCompleteAndDesiredDepth) {
  check(&TlmGuidance::complete, true, kValid, 1);
  // u27 at 1 cm from -1 km: raw = (s + 1000 m) / 1 cm, up to 1,341 km (the survey range's
  // 1,000 km and more), and the approach to the path's start before 0.
  constexpr Field progress{13, 27, false};
  check(&TlmGuidance::progress_m, -1000.0f, progress, 0, 5e-3);
  check(&TlmGuidance::progress_m, -15.3f, progress, 98470, 5e-3);
  check(&TlmGuidance::progress_m, 123.45f, progress, 112345, 5e-3);
  check(&TlmGuidance::progress_m, 1000000.0f, progress, 100100000, 5e-3);
  check(&TlmGuidance::progress_m, 1341177.0f, progress, 134217700, 5e-3);
  // Like NAV_DEPTH: raw = (z + 10 m) / 1 mm.
  constexpr Field depth{40, 24, false};
  check(&TlmGuidance::depth_desired_m, -10.0f, depth, 0, 5e-4);
  check(&TlmGuidance::depth_desired_m, 11000.0f, depth, 11010000, 5e-4);
  check(&TlmGuidance::depth_desired_m, -9.999f, depth, 1, 5e-4);
}

TEST(Signals, TlmHeadingAnglesAtOneTenthMilliradian) {
  const Field fields[] = {{16, 16, true}, {32, 16, true}, {48, 16, true}};
  float TlmHeading::*members[] = {&TlmHeading::course_desired_rad, &TlmHeading::heading_desired_rad,
                                  &TlmHeading::heading_ref_rad};
  for (int i = 0; i < 3; ++i) {
    check(members[i], -3.1416f, fields[i], -31416, 5e-5);
    check(members[i], 3.1416f, fields[i], 31416, 5e-5);
    check(members[i], -3.1415f, fields[i], -31415, 5e-5);
  }
}

TEST(Signals, TlmControlOutputsAndSaturationFlags) {
  check(&TlmControl::port_saturated, true, Field{12, 1, false}, 1);
  check(&TlmControl::starboard_saturated, true, Field{13, 1, false}, 1);
  check(&TlmControl::rudder_saturated, true, Field{14, 1, false}, 1);
  check(&TlmControl::stern_plane_saturated, true, Field{15, 1, false}, 1);
  constexpr Field thrust{16, 16, true};
  check(&TlmControl::thrust_n, -3276.7f, thrust, -32767, 5e-2);
  check(&TlmControl::thrust_n, 3276.7f, thrust, 32767, 5e-2);
  check(&TlmControl::thrust_n, -3276.6f, thrust, -32766, 5e-2);
  constexpr Field pitch{32, 16, true};
  check(&TlmControl::pitch_command_rad, -1.5708f, pitch, -15708, 5e-5);
  check(&TlmControl::pitch_command_rad, 1.5708f, pitch, 15708, 5e-5);
  check(&TlmControl::pitch_command_rad, -1.5707f, pitch, -15707, 5e-5);
  constexpr Field surge{48, 16, true};
  check(&TlmControl::surge_ref_mps, -32.767f, surge, -32767, 5e-4);
  check(&TlmControl::surge_ref_mps, 32.767f, surge, 32767, 5e-4);
  check(&TlmControl::surge_ref_mps, -32.766f, surge, -32766, 5e-4);
}

TEST(Signals, CmdModeLabelledValues) {
  constexpr Field mode{16, 8, false};
  check(&CmdMode::mode, ModeRequest::Idle, mode, 1);
  check(&CmdMode::mode, ModeRequest::Abort, mode, 3);
  check(&CmdMode::mode, ModeRequest::Run, mode, 2);
}

TEST(Signals, CmdPathId) {
  constexpr Field path{16, 8, false};
  check(&CmdPath::path_id, std::uint8_t{0}, path, 0);
  check(&CmdPath::path_id, std::uint8_t{255}, path, 255);
  check(&CmdPath::path_id, std::uint8_t{1}, path, 1);
}

TEST(Signals, CmdParamIdAndFloatValue) {
  constexpr Field id{16, 8, false};
  constexpr Field value{24, 32, false};
  check(&CmdParam::param_id, std::uint8_t{0}, id, 0);
  check(&CmdParam::param_id, std::uint8_t{255}, id, 255);
  check(&CmdParam::param_id, std::uint8_t{1}, id, 1);
  // IEEE-754 binary32 bit patterns: -FLT_MAX 0xFF7FFFFF, FLT_MAX 0x7F7FFFFF, 1.0 0x3F800000,
  // smallest subnormal 0x00000001 (the finest step a float has).
  check(&CmdParam::value, -std::numeric_limits<float>::max(), value, 0xFF7FFFFF);
  check(&CmdParam::value, std::numeric_limits<float>::max(), value, 0x7F7FFFFF);
  check(&CmdParam::value, 1.0f, value, 0x3F800000);
  check(&CmdParam::value, std::numeric_limits<float>::denorm_min(), value, 0x00000001);
}

TEST(Signals, CmdAckFields) {
  check(&CmdAck::result, AckResult::Accepted, Field{12, 4, false}, 0);
  check(&CmdAck::result, AckResult::ValueOutOfRange, Field{12, 4, false}, 3);
  check(&CmdAck::result, AckResult::RejectedInMode, Field{12, 4, false}, 1);
  check(&CmdAck::command, CommandKind::Mode, Field{16, 4, false}, 0);
  check(&CmdAck::command, CommandKind::Param, Field{16, 4, false}, 2);
  check(&CmdAck::command, CommandKind::Path, Field{16, 4, false}, 1);
  check(&CmdAck::command_counter, std::uint8_t{0}, Field{20, 4, false}, 0);
  check(&CmdAck::command_counter, std::uint8_t{15}, Field{20, 4, false}, 15);
  check(&CmdAck::command_counter, std::uint8_t{1}, Field{20, 4, false}, 1);
  check(&CmdAck::argument, std::uint8_t{0}, Field{24, 8, false}, 0);
  check(&CmdAck::argument, std::uint8_t{255}, Field{24, 8, false}, 255);
  check(&CmdAck::argument, std::uint8_t{1}, Field{24, 8, false}, 1);
  check(&CmdAck::value, -std::numeric_limits<float>::max(), Field{32, 32, false}, 0xFF7FFFFF);
  check(&CmdAck::value, std::numeric_limits<float>::max(), Field{32, 32, false}, 0x7F7FFFFF);
  check(&CmdAck::value, -2.0f, Field{32, 32, false}, 0xC0000000);
}
