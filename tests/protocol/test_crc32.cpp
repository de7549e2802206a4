// CRC-32P4: the AUTOSAR check value, agreement with a bitwise reference; the seal's digest
// parts and a sender's seal, computed again from first principles.
#include <CppUTest/TestHarness.h>

#include <array>
#include <cstdint>

#include "firmware/protocol/bits.hpp"
#include "firmware/protocol/codec.hpp"
#include "firmware/protocol/crc32.hpp"
#include "firmware/protocol/seal.hpp"
#include "firmware/protocol/tx_sequencer.hpp"
#include "tests/protocol/reference.hpp"

using namespace auv::protocol;

namespace {
constexpr std::array<std::uint8_t, 9> kCheckInput{'1', '2', '3', '4', '5', '6', '7', '8', '9'};
}

TEST_GROUP(Crc32){};

TEST(Crc32, P4CheckValueIs0x1697D06A) {
  // AUTOSAR SWS CRC Library, CRC32P4: poly 0xF4ACFB13, check("123456789") = 0x1697D06A.
  LONGS_EQUAL(0x1697D06Au, crc32::p4(kCheckInput));
  LONGS_EQUAL(0x1697D06Au, reference::crc32p4(kCheckInput.data(), 9));
}

TEST(Crc32, EmptyInputIsInitThroughXor) {
  const std::array<std::uint8_t, 0> none{};
  LONGS_EQUAL(0x00000000u, crc32::p4(none));
}

TEST(Crc32, BothTablesAgreeWithBitwiseReference) {
  std::uint32_t seed = 99;
  for (unsigned length = 1; length <= 12; ++length) {
    std::array<std::uint8_t, 12> bytes{};
    for (unsigned i = 0; i < length; ++i) {
      seed = seed * 1103515245u + 12345u;
      bytes[i] = static_cast<std::uint8_t>(seed >> 23);
    }
    const std::span<const std::uint8_t> input = std::span<const std::uint8_t>(bytes).first(length);
    const std::uint32_t expected = reference::crc32p4(bytes.data(), length);
    LONGS_EQUAL(expected, crc32::p4(input));
    LONGS_EQUAL(expected, crc32::finish(crc32::update_bytewise(crc32::kInit, input)));
    LONGS_EQUAL(expected, crc32::finish(crc32::update_nibblewise(crc32::kInit, input)));
  }
}

TEST(Crc32, UpdateChainsLikeOneCall) {
  const std::span<const std::uint8_t> all(kCheckInput);
  const std::uint32_t chained =
      crc32::finish(crc32::update(crc32::update(crc32::kInit, all.first(4)), all.subspan(4)));
  LONGS_EQUAL(crc32::p4(all), chained);
}

TEST_GROUP(SealDigest){};

TEST(SealDigest, GroupsAreTheTablesAndInIdOrder) {
  const std::size_t nav_seal = message_index(ids::kNavSeal);
  LONGS_EQUAL(8, seal::member_count(nav_seal));  // SYNC and the seven NAV parts
  LONGS_EQUAL(message_index(ids::kSync), seal::member_index(nav_seal, 0));
  LONGS_EQUAL(message_index(ids::kNavGroundVelocity), seal::member_index(nav_seal, 6));
  LONGS_EQUAL(message_index(ids::kNavOrigin), seal::member_index(nav_seal, 7));
  LONGS_EQUAL(3, seal::member_count(message_index(ids::kCmdSeal)));
  // ACT, NODE_STATUS, the three NODE_RX_*, NODE_ABORT, NODE_HEALTH, the six TLM and CMD_ACK.
  LONGS_EQUAL(14, seal::member_count(message_index(ids::kNodeSeal)));
  LONGS_EQUAL(14, seal::largest_group());
  LONGS_EQUAL(2, seal::kPlaces[message_index(ids::kCmdParam)].position);
}

TEST(SealDigest, ASendersSealIsTheCrcOfItsBytesAndItsMembersInIdOrder) {
  TxSequencer tx;
  const CanFrame depth = tx.encode(NavDepth{3.0f, true}).frame;  // sent first ...
  const CanFrame sync = tx.encode(Sync{41}).frame;               // ... but member 0
  CHECK_TRUE(tx.pending(ids::kNavSeal));
  CHECK_FALSE(tx.pending(ids::kCmdSeal));
  const CanFrame s = tx.seal(ids::kNavSeal).frame;
  CHECK_FALSE(tx.pending(ids::kNavSeal));
  LONGS_EQUAL(ids::kNavSeal, s.id);
  LONGS_EQUAL(8, s.dlc);
  LONGS_EQUAL(reference::e2e_crc(s), s.data[0]);
  const std::uint64_t word = bits::load(s);
  LONGS_EQUAL(0x05, bits::extract(word, 16, 16));  // SYNC is member 0, NAV_DEPTH member 2
  LONGS_EQUAL(reference::seal_digest(s, {sync, depth}),
              static_cast<std::uint32_t>(bits::extract(word, 32, 32)));
  // The library's digest functions agree.
  const std::uint32_t state =
      seal::digest_add(seal::digest_add(seal::digest_start(s), sync), depth);
  LONGS_EQUAL(reference::seal_digest(s, {sync, depth}), seal::digest_finish(state));
}

TEST(SealDigest, BytesBeyondTheDlcAreNotCovered) {
  TxSequencer tx;
  CanFrame depth = tx.encode(NavDepth{3.0f, true}).frame;  // DLC 5
  const CanFrame s = tx.seal(ids::kNavSeal).frame;
  const std::uint32_t a = seal::digest_add(seal::digest_start(s), depth);
  depth.data[7] = 0x55;
  LONGS_EQUAL(a, seal::digest_add(seal::digest_start(s), depth));
}

TEST(SealDigest, AMemberEncodedTwiceIsInTheGroupOnceTheLaterFrame) {
  TxSequencer tx;
  (void)tx.encode(NavDepth{1.0f, true});
  const CanFrame later = tx.encode(NavDepth{2.0f, true}).frame;
  const CanFrame s = tx.seal(ids::kNavSeal).frame;
  const std::uint64_t word = bits::load(s);
  LONGS_EQUAL(0x04, bits::extract(word, 16, 16));  // NAV_DEPTH is the third member
  LONGS_EQUAL(reference::seal_digest(s, {later}),
              static_cast<std::uint32_t>(bits::extract(word, 32, 32)));
}

TEST(SealDigest, SealsCountLikeAnyIdAndGroupsStartEmpty) {
  TxSequencer tx;
  for (unsigned i = 0; i < 18; ++i) {
    (void)tx.encode(CmdMode{});
    LONGS_EQUAL(i % 16, e2e::counter_of(tx.seal(ids::kCmdSeal).frame));
  }
  CHECK_FALSE(tx.pending(ids::kCmdSeal));
}
