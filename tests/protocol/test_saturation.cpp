// Encoding a value outside its signal's range saturates at the nearer limit and reports
// which signal; it never wraps. NaN encodes as the raw value nearest to zero, reported.
#include <CppUTest/TestHarness.h>

#include <cmath>
#include <cstdint>
#include <limits>

#include "firmware/protocol/codec.hpp"
#include "firmware/protocol/messages.hpp"
#include "tests/protocol/reference.hpp"
#include "tests/protocol/test_support.hpp"

using namespace auv::protocol;

TEST_GROUP(Saturation){};

TEST(Saturation, PositionBeyondRangeClampsAndFlagsItsSignal) {
  NavPosition position;
  position.north_m = 1.0e6f;
  position.east_m = -1.0e6f;
  const Encoded encoded = encode(position, 0);
  // Signal order: valid (bit 0 of the mask), north (bit 1), east (bit 2).
  LONGS_EQUAL(0b110, encoded.saturated_mask);
  CHECK(encoded.saturated());
  CHECK_EQUAL(std::int64_t{8388607}, reference::field(encoded.frame, 16, 24, true));
  // The minimum is -8388.607 m (raw -8388607), not the representable -8388608.
  CHECK_EQUAL(std::int64_t{-8388607}, reference::field(encoded.frame, 40, 24, true));
  const Decoded<NavPosition> decoded = decode<NavPosition>(encoded.frame);
  CHECK_EQUAL(RxStatus::kOk, decoded.status);
  DOUBLES_EQUAL(8388.607, decoded.message.north_m, 1e-3);
  DOUBLES_EQUAL(-8388.607, decoded.message.east_m, 1e-3);
}

TEST(Saturation, InfinitiesAndHugeValuesClampToTheLimitOfTheirSign) {
  // Beyond 2^36 the integer scaling does not multiply (x * N could overflow): every such
  // value is past every scaled signal's range, in the direction of its sign.
  NavPosition position;
  position.north_m = std::numeric_limits<float>::infinity();
  position.east_m = -1.0e30f;
  Encoded encoded = encode(position, 0);
  LONGS_EQUAL(0b110, encoded.saturated_mask);
  CHECK_EQUAL(std::int64_t{8388607}, reference::field(encoded.frame, 16, 24, true));
  CHECK_EQUAL(std::int64_t{-8388607}, reference::field(encoded.frame, 40, 24, true));
  position.north_m = -std::numeric_limits<float>::infinity();
  position.east_m = 6.9e10f;  // just above 2^36
  encoded = encode(position, 0);
  LONGS_EQUAL(0b110, encoded.saturated_mask);
  CHECK_EQUAL(std::int64_t{-8388607}, reference::field(encoded.frame, 16, 24, true));
  CHECK_EQUAL(std::int64_t{8388607}, reference::field(encoded.frame, 40, 24, true));
}

TEST(Saturation, DecodedValuesAreTheNearestFloatToTheirStep) {
  NavPosition position;
  position.valid = true;
  position.north_m = 0.001f;
  position.east_m = -8388.607f;
  const Decoded<NavPosition> decoded = decode<NavPosition>(encode(position, 0).frame);
  CHECK(decoded.ok());
  // raw 1 and -8388607 at 1 mm: the floats nearest to 1/1000 and -8388607/1000.
  CHECK(0.001f == decoded.message.north_m);
  CHECK(-8388.607f == decoded.message.east_m);
}

TEST(Saturation, RpmFarOutsideDoesNotWrapInThirteenBits) {
  ActCommand command;
  // 40000 would wrap to 40000 - 5 * 8192 = -960 in a 13-bit field.
  command.port_rpm = 40000.0f;
  command.starboard_rpm = -40000.0f;
  command.rudder_rad = 0.9f;
  command.stern_plane_rad = -0.61f;  // inside the range: not flagged
  const Encoded encoded = encode(command, 0);
  LONGS_EQUAL(0b0111, encoded.saturated_mask);
  CHECK_EQUAL(std::int64_t{4000}, reference::field(encoded.frame, 12, 13, true));
  CHECK_EQUAL(std::int64_t{-4000}, reference::field(encoded.frame, 25, 13, true));
  CHECK_EQUAL(std::int64_t{4000}, reference::field(encoded.frame, 38, 13, true));
  CHECK_EQUAL(std::int64_t{-3050}, reference::field(encoded.frame, 51, 13, true));
}

TEST(Saturation, WithinHalfAStepOfTheLimitRoundsOntoItUnflagged) {
  ActCommand command;
  command.rudder_rad = 0.80009f;  // 4000.45 steps: rounds to 4000
  Encoded encoded = encode(command, 0);
  LONGS_EQUAL(0, encoded.saturated_mask);
  CHECK_EQUAL(std::int64_t{4000}, reference::field(encoded.frame, 38, 13, true));
  command.rudder_rad = 0.80011f;  // 4000.55 steps: would round to 4001
  encoded = encode(command, 0);
  LONGS_EQUAL(0b0100, encoded.saturated_mask);
  CHECK_EQUAL(std::int64_t{4000}, reference::field(encoded.frame, 38, 13, true));
  command.rudder_rad = -0.80009f;
  LONGS_EQUAL(0, encode(command, 0).saturated_mask);
  command.rudder_rad = -0.80011f;
  LONGS_EQUAL(0b0100, encode(command, 0).saturated_mask);
}

TEST(Saturation, NanEncodesAsZeroAndIsReported) {
  NavAttitude attitude;
  attitude.valid = true;
  attitude.yaw_rad = std::numeric_limits<float>::quiet_NaN();
  const Encoded encoded = encode(attitude, 0);
  LONGS_EQUAL(0b1000, encoded.saturated_mask);
  CHECK_EQUAL(std::int64_t{0}, reference::field(encoded.frame, 48, 16, true));
}

TEST(Saturation, NanDepthEncodesAsZeroMetresThroughTheOffset) {
  NavDepth depth;
  depth.depth_m = std::numeric_limits<float>::quiet_NaN();
  const Encoded encoded = encode(depth, 0);
  LONGS_EQUAL(0b10, encoded.saturated_mask);
  // 0 m is raw (0 + 10) / 0.001 = 10000.
  CHECK_EQUAL(std::int64_t{10000}, reference::field(encoded.frame, 16, 24, false));
}

TEST(Saturation, IntegersSaturateAtTheirFieldWidth) {
  NodeStatus status;
  status.cycle_time_us = 100000;
  status.overruns = 1000;
  const Encoded encoded = encode(status, 0);
  // mode 0, fault_bits 1, cycle 2, max cycle 3, overruns 4.
  LONGS_EQUAL(0b10100, encoded.saturated_mask);
  CHECK_EQUAL(std::int64_t{65535}, reference::field(encoded.frame, 24, 16, false));
  CHECK_EQUAL(std::int64_t{255}, reference::field(encoded.frame, 56, 8, false));
}

TEST(Saturation, FloatSignalClampsInfinityAndZeroesNan) {
  CmdParam param;
  param.value = std::numeric_limits<float>::infinity();
  Encoded encoded = encode(param, 0);
  LONGS_EQUAL(0b10, encoded.saturated_mask);
  CHECK_EQUAL(std::int64_t{0x7F7FFFFF}, reference::field(encoded.frame, 24, 32, false));
  param.value = -std::numeric_limits<float>::infinity();
  encoded = encode(param, 0);
  CHECK_EQUAL(std::int64_t{0xFF7FFFFF}, reference::field(encoded.frame, 24, 32, false));
  param.value = std::numeric_limits<float>::quiet_NaN();
  encoded = encode(param, 0);
  LONGS_EQUAL(0b10, encoded.saturated_mask);
  CHECK_EQUAL(std::int64_t{0}, reference::field(encoded.frame, 24, 32, false));
}

TEST(Saturation, InRangeValuesAreNotFlagged) {
  ActCommand command;
  command.port_rpm = 1500.0f;
  command.starboard_rpm = -1500.0f;
  command.rudder_rad = 0.35f;
  command.stern_plane_rad = -0.6f;
  LONGS_EQUAL(0, encode(command, 0).saturated_mask);
}

TEST(Saturation, CounterIsTakenModulo16) {
  const Encoded encoded = encode(Sync{}, 17);
  LONGS_EQUAL(1, encoded.frame.data[1] & 0x0F);
}
