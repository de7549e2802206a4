// Whole frames against hand-assembled bytes: header placement, little-endian fields, bytes
// beyond the signals, and decoding of a frame built byte by byte.
#include <CppUTest/TestHarness.h>

#include <cstdint>

#include "firmware/protocol/codec.hpp"
#include "firmware/protocol/messages.hpp"
#include "tests/protocol/reference.hpp"
#include "tests/protocol/test_support.hpp"

using namespace auv::protocol;

TEST_GROUP(Layout){};

TEST(Layout, SyncFrameBytes) {
  Sync sync;
  sync.tick = 0x12345678;
  const Encoded encoded = encode(sync, 5);
  LONGS_EQUAL(0x080, encoded.frame.id);
  LONGS_EQUAL(6, encoded.frame.dlc);
  LONGS_EQUAL(0x05, encoded.frame.data[1]);  // counter, high nibble unused
  LONGS_EQUAL(0x78, encoded.frame.data[2]);  // tick, least significant byte first
  LONGS_EQUAL(0x56, encoded.frame.data[3]);
  LONGS_EQUAL(0x34, encoded.frame.data[4]);
  LONGS_EQUAL(0x12, encoded.frame.data[5]);
  LONGS_EQUAL(0x00, encoded.frame.data[6]);  // beyond the DLC: zero
  LONGS_EQUAL(0x00, encoded.frame.data[7]);
  // data id 0x7080 (version 7, id 0x080), low byte first, then bytes 1..5.
  LONGS_EQUAL(reference::crc8({0x80, 0x70, 0x05, 0x78, 0x56, 0x34, 0x12}, 0, 0),
              encoded.frame.data[0]);
}

TEST(Layout, ValidFlagIsBitFourOfByteOne) {
  NavPosition position;
  position.valid = true;
  const Encoded encoded = encode(position, 3);
  LONGS_EQUAL(0x13, encoded.frame.data[1]);
}

TEST(Layout, ActCommandDecodedFromHandAssembledBytes) {
  // port 1000 rpm   raw 1000  = 0x3E8  at bits 12..24 -> word |= 0x3E8 << 12
  // starboard -1    raw 0x1FFF        at bits 25..37 -> word |= 0x1FFF << 25
  // rudder 0        raw 0             at bits 38..50
  // stern 0.2 mrad  raw 1             at bit  51     -> word |= 1 << 51
  // word = 0x0008'003F'FE3E'8000 -> bytes (LSB first) 00 80 3E FE 3F 00 08 00
  CanFrame frame{0x100, 8, {0x00, 0x80, 0x3E, 0xFE, 0x3F, 0x00, 0x08, 0x00}};
  frame.data[1] = static_cast<std::uint8_t>(frame.data[1] | 0x07);  // counter 7
  frame.data[0] = reference::e2e_crc(frame);
  const Decoded<ActCommand> decoded = decode<ActCommand>(frame);
  CHECK_EQUAL(RxStatus::kOk, decoded.status);
  LONGS_EQUAL(7, decoded.counter);
  DOUBLES_EQUAL(1000.0, decoded.message.port_rpm, 1e-6);
  DOUBLES_EQUAL(-1.0, decoded.message.starboard_rpm, 1e-6);
  DOUBLES_EQUAL(0.0, decoded.message.rudder_rad, 1e-9);
  DOUBLES_EQUAL(2e-4, decoded.message.stern_plane_rad, 1e-9);
}

TEST(Layout, DecodeOfAnotherMessagesFrameIsUnknownId) {
  const Encoded position = encode(NavPosition{}, 0);
  CHECK_EQUAL(RxStatus::kUnknownId, decode<NavDepth>(position.frame).status);
  CHECK_EQUAL(RxStatus::kOk, decode<NavPosition>(position.frame).status);
}

TEST(Layout, DecodeRejectsWhatTheFrameItselfShowsIsWrong) {
  CanFrame frame = encode(NavAttitude{}, 0).frame;
  frame.data[3] ^= 0x01;
  CHECK_EQUAL(RxStatus::kBadCrc, decode<NavAttitude>(frame).status);
  frame = encode(NavAttitude{}, 0).frame;
  frame.dlc = 7;
  CHECK_EQUAL(RxStatus::kWrongDlc, decode<NavAttitude>(frame).status);
}

TEST(Layout, DefaultMessagesRoundTrip) {
  // Defaults are valid wire values (the node can send a default-built message).
  CHECK_EQUAL(RxStatus::kOk, decode<CmdMode>(encode(CmdMode{}, 0).frame).status);
  CHECK_EQUAL(RxStatus::kOk, decode<CmdAck>(encode(CmdAck{}, 0).frame).status);
  CHECK_EQUAL(RxStatus::kOk, decode<NodeStatus>(encode(NodeStatus{}, 0).frame).status);
  CHECK_EQUAL(RxStatus::kOk, decode<TlmSteering>(encode(TlmSteering{}, 0).frame).status);
}
