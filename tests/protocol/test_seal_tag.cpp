// The seals' groups and tags (firmware/protocol/seal.hpp, tx_sequencer.hpp): a sender's
// seal computed again from first principles (tests/protocol/reference.hpp), what the tag
// covers, the freshness bits, and the *_FRESHNESS sync a stream's first group carries.
#include <array>
#include <cstdint>

#include "firmware/protocol/bits.hpp"
#include "firmware/protocol/codec.hpp"
#include "firmware/protocol/seal.hpp"
#include "firmware/protocol/tx_sequencer.hpp"
#include "hal/loopback/ram_freshness_store.hpp"
#include "tests/protocol/reference.hpp"
#include "tests/support/bus_key.hpp"
#include "tests/support/failing_freshness_store.hpp"

// After the standard headers: CppUTest's leak checks redefine new.
#include <CppUTest/TestHarness.h>

using namespace auv::protocol;
using auv::test::test_bus_key;

TEST_GROUP(SealTag) {
  auv::hal::RamFreshnessStore store;
  TxSequencer tx{test_bus_key(), store, Node::Sim};
};

TEST(SealTag, GroupsAreTheTablesAndInIdOrder) {
  const std::size_t nav_seal = message_index(ids::kNavSeal);
  LONGS_EQUAL(9, seal::member_count(nav_seal));  // SYNC, the seven NAV parts, NAV_FRESHNESS
  LONGS_EQUAL(message_index(ids::kSync), seal::member_index(nav_seal, 0));
  LONGS_EQUAL(message_index(ids::kNavGroundVelocity), seal::member_index(nav_seal, 6));
  LONGS_EQUAL(message_index(ids::kNavOrigin), seal::member_index(nav_seal, 7));
  LONGS_EQUAL(message_index(ids::kNavFreshness), seal::member_index(nav_seal, 8));
  LONGS_EQUAL(4, seal::member_count(message_index(ids::kCmdSeal)));
  // ACT, NODE_STATUS, the three NODE_RX_*, NODE_ABORT, NODE_HEALTH, NODE_FRESHNESS,
  // NODE_AUTH, the six TLM and CMD_ACK: the sixteen a seal can name.
  LONGS_EQUAL(16, seal::member_count(message_index(ids::kNodeSeal)));
  LONGS_EQUAL(16, seal::largest_group());
  LONGS_EQUAL(2, seal::kPlaces[message_index(ids::kCmdParam)].position);
  LONGS_EQUAL(0, seal::stream_of(message_index(ids::kCmdSeal)));
  LONGS_EQUAL(2, seal::stream_of(message_index(ids::kNodeSeal)));
}

TEST(SealTag, AStreamsFirstGroupCarriesASyncAndTheSealsTagIsTheCmacOfItsGroup) {
  const CanFrame depth = tx.encode(NavDepth{3.0f, true}).frame;  // sent first ...
  const CanFrame sync = tx.encode(Sync{41}).frame;               // ... but member 0
  CHECK_TRUE(tx.pending(ids::kNavSeal));
  LONGS_EQUAL(1u, tx.next_value(Stream::Nav));  // a first boot: values from 1
  const SealFrames out = tx.seal(ids::kNavSeal);
  LONGS_EQUAL(2, out.count);
  const CanFrame& fresh = out.frames[0];
  const CanFrame& s = out.seal();
  LONGS_EQUAL(ids::kNavFreshness, fresh.id);
  const Decoded<NavFreshness> f = decode<NavFreshness>(fresh);
  CHECK_TRUE(f.ok());
  CHECK_TRUE(f.message.kind == FreshnessKind::Sync);
  CHECK_TRUE(f.message.stream == Stream::Nav);
  LONGS_EQUAL(1u, f.message.value);
  LONGS_EQUAL(ids::kNavSeal, s.id);
  LONGS_EQUAL(8, s.dlc);
  LONGS_EQUAL(reference::e2e_crc(s), s.data[0]);
  LONGS_EQUAL(1, e2e::counter_of(s));  // value 1: counter 1, freshness bits 0
  LONGS_EQUAL(1, e2e::counter_of(depth));
  const std::uint64_t word = bits::load(s);
  LONGS_EQUAL(0, bits::extract(word, 12, 4));
  LONGS_EQUAL(0x105, bits::extract(word, 16, 16));  // SYNC 0, NAV_DEPTH 2, NAV_FRESHNESS 8
  LONGS_EQUAL(reference::seal_tag(test_bus_key(), 1, s, {sync, depth, fresh}),
              static_cast<std::uint32_t>(bits::extract(word, 32, 32)));
  CHECK_FALSE(tx.pending(ids::kNavSeal));
  // The next group: no sync; the library's digest agrees with the reference.
  const CanFrame depth2 = tx.encode(NavDepth{4.0f, true}).frame;
  const SealFrames next = tx.seal(ids::kNavSeal);
  LONGS_EQUAL(1, next.count);
  seal::Digest digest(test_bus_key(), 2, next.seal());
  digest.add(depth2);
  LONGS_EQUAL(reference::seal_tag(test_bus_key(), 2, next.seal(), {depth2}), digest.tag());
  LONGS_EQUAL(digest.tag(),
              static_cast<std::uint32_t>(bits::extract(bits::load(next.seal()), 32, 32)));
}

TEST(SealTag, TheTagDependsOnTheKeyAndTheFullFreshnessValueNotOnBytesBeyondTheDlc) {
  CanFrame depth = tx.encode(NavDepth{3.0f, true}).frame;  // DLC 5
  const CanFrame s = tx.seal(ids::kNavSeal).seal();
  const auto tag_of = [&](const auv::crypto::CmacKey& key, std::uint32_t value) {
    seal::Digest d(key, value, s);
    d.add(depth);
    return d.tag();
  };
  const std::uint32_t a = tag_of(test_bus_key(), 1);
  depth.data[7] = 0x55;
  LONGS_EQUAL(a, tag_of(test_bus_key(), 1));
  const auv::crypto::CmacKey other(auv::test::kOtherBusKeyBytes);
  CHECK(a != tag_of(other, 1));
  CHECK(a != tag_of(test_bus_key(), 1 + 256));  // the same 8 bits sent, another value
}

TEST(SealTag, AMemberEncodedTwiceIsInTheGroupOnceTheLaterFrame) {
  (void)tx.encode(NavDepth{1.0f, true});
  const CanFrame later = tx.encode(NavDepth{2.0f, true}).frame;
  const SealFrames out = tx.seal(ids::kNavSeal);
  const std::uint64_t word = bits::load(out.seal());
  LONGS_EQUAL(0x104, bits::extract(word, 16, 16));  // NAV_DEPTH third, NAV_FRESHNESS ninth
  LONGS_EQUAL(reference::seal_tag(test_bus_key(), 1, out.seal(), {later, out.frames[0]}),
              static_cast<std::uint32_t>(bits::extract(word, 32, 32)));
}

TEST(SealTag, CountersAndFreshnessBitsFollowTheValueAndAStreamOnlyItsSenderSeals) {
  for (unsigned i = 1; i <= 40; ++i) {
    (void)tx.encode(CmdMode{});
    const CanFrame s = tx.seal(ids::kCmdSeal).seal();
    LONGS_EQUAL(i % 16, e2e::counter_of(s));
    LONGS_EQUAL((i >> 4) & 0xFu, bits::extract(bits::load(s), 12, 4));
  }
  CHECK_FALSE(tx.pending(ids::kCmdSeal));
  // The simulator does not send the node's stream: its seal gives nothing, and the group is
  // dropped.
  (void)tx.encode(TlmTracking{});
  CHECK_TRUE(tx.seal(ids::kNodeSeal).empty());
  LONGS_EQUAL(1u, tx.groups_dropped());
}

TEST(SealTag, AStoreThatFailsItsChecksStopsTheStream) {
  auv::test::FailingFreshnessStore broken(auv::hal::FreshnessStatus::kCorrupt,
                                          auv::hal::FreshnessStatus::kIoError);
  TxSequencer stopped(test_bus_key(), broken, Node::Sim);
  (void)stopped.encode(CmdMode{});
  CHECK_TRUE(stopped.seal(ids::kCmdSeal).empty());
  LONGS_EQUAL(1u, stopped.groups_dropped());
}

TEST(SealTag, TheReserveIsStoredBeforeAValueBeyondItIsSent) {
  (void)tx.encode(CmdMode{});
  (void)tx.seal(ids::kCmdSeal);
  std::uint64_t reserve = 0;
  CHECK_TRUE(store.load(0, reserve) == auv::hal::FreshnessStatus::kOk);
  LONGS_EQUAL(1 + freshness::kSenderReserve, reserve);
  // A "reboot": a new sequencer on the same store goes on at the reserve.
  TxSequencer again(test_bus_key(), store, Node::Sim);
  LONGS_EQUAL(reserve, again.next_value(Stream::Cmd));
}
