// Receive-side checker: the stateless checks and their counters; frames held until their
// seal; the tag under the bus key and the freshness value (what a stranger's frames, a
// recording played back, the wrong key or a flipped bit can and cannot do); lost groups, a
// sender's restart and a lost store. None of it is fatal: every call returns a status.
#include <cstdint>
#include <vector>

#include "firmware/protocol/bits.hpp"
#include "firmware/protocol/codec.hpp"
#include "firmware/protocol/e2e.hpp"
#include "firmware/protocol/messages.hpp"
#include "firmware/protocol/rx_checker.hpp"
#include "firmware/protocol/tx_sequencer.hpp"
#include "hal/loopback/ram_freshness_store.hpp"
#include "tests/protocol/reference.hpp"
#include "tests/protocol/test_support.hpp"
#include "tests/support/bus_key.hpp"
#include "tests/support/failing_freshness_store.hpp"

// After the standard headers: CppUTest's leak checks redefine new.
#include <CppUTest/TestHarness.h>

using namespace auv::protocol;
using auv::hal::RamFreshnessStore;
using auv::test::Sender;
using auv::test::test_bus_key;
using auv::test::tick_of;
using auv::test::well_formed;

TEST_GROUP(RxChecker) {
  RamFreshnessStore store;
  RxChecker checker{test_bus_key(), store, Node::Autopilot};
  Sender sim;
  std::uint32_t frames = 0;

  RxStatus give(const CanFrame& f) {
    ++frames;
    return checker.check(f);
  }
  /// What seal() sent: the *_FRESHNESS frame (held) and the seal; the seal's status.
  RxStatus give(const SealFrames& sent) {
    RxStatus status = RxStatus::kUnknownId;
    for (const CanFrame& f : sent) {
      status = give(f);
    }
    return status;
  }
  /// One genuine tick: SYNC, NAV_DEPTH, NAV_SEAL; the seal's status.
  RxStatus genuine_tick(std::uint32_t tick) {
    EXPECT_STATUS(RxStatus::kPending, give(sim.sync(tick)));
    EXPECT_STATUS(RxStatus::kPending, give(sim.depth(1.0f)));
    return give(sim.seal());
  }
  /// The SYNC tick the last check released, or 0xFFFFFFFF.
  std::uint32_t released_tick() const {
    for (const CanFrame& f : checker.committed()) {
      if (f.id == ids::kSync) {
        return tick_of(f);
      }
    }
    return 0xFFFFFFFFu;
  }
  void teardown() override {
    // Every frame checked is accepted, rejected, or still held.
    const RxCounters& c = checker.counters();
    LONGS_EQUAL(frames, c.accepted + c.rejected() + checker.held());
  }
};

TEST(RxChecker, NothingIsReleasedBeforeItsSealThenTheGroupInIdOrder) {
  EXPECT_STATUS(RxStatus::kPending, give(sim.depth(2.0f)));
  EXPECT_STATUS(RxStatus::kPending, give(sim.sync(7)));
  LONGS_EQUAL(0, checker.committed().size());
  LONGS_EQUAL(0, checker.counters().accepted);
  LONGS_EQUAL(2, checker.held());
  EXPECT_STATUS(RxStatus::kOk, give(sim.seal()));  // the stream's first: NAV_FRESHNESS too
  LONGS_EQUAL(3, checker.committed().size());
  LONGS_EQUAL(ids::kSync, checker.committed()[0].frame().id);  // member 0, though sent second
  LONGS_EQUAL(ids::kNavDepth, checker.committed()[1].frame().id);
  LONGS_EQUAL(ids::kNavFreshness, checker.committed()[2].frame().id);
  LONGS_EQUAL(7, released_tick());
  LONGS_EQUAL(4, checker.counters().accepted);
  LONGS_EQUAL(0, checker.held());
  LONGS_EQUAL(1u, checker.last_value(Stream::Nav));
  // The next check releases nothing more.
  EXPECT_STATUS(RxStatus::kPending, give(sim.sync(8)));
  LONGS_EQUAL(0, checker.committed().size());
}

TEST(RxChecker, AReceiverWithoutHistoryTakesAStreamWithinTheWindowOfItsStart) {
  for (int i = 0; i < 11; ++i) {
    (void)sim.sync(0);
    (void)sim.seal();  // never heard: this receiver starts late
  }
  CHECK_FALSE(checker.request(Stream::Nav).has_value());  // no history, no evidence: no request
  EXPECT_STATUS(RxStatus::kOk, genuine_tick(100));
  EXPECT_STATUS(RxStatus::kOk, genuine_tick(101));
  LONGS_EQUAL(0, checker.counters().rejected());
  LONGS_EQUAL(13u, checker.last_value(Stream::Nav));
  CHECK_FALSE(checker.request(Stream::Nav).has_value());
}

TEST(RxChecker, AStreamFarAheadIsTakenFromItsSyncAndOnlyWithIt) {
  sim.tx.raise(Stream::Nav, 1000000);             // a sender long running (or raised by a request)
  EXPECT_STATUS(RxStatus::kOk, genuine_tick(1));  // its group carries the sync
  LONGS_EQUAL(1000001u, checker.last_value(Stream::Nav));
  EXPECT_STATUS(RxStatus::kOk, genuine_tick(2));
  // Without the sync the same jump is refused: beyond the window, nothing to build it from.
  Sender far;
  far.tx.raise(Stream::Nav, 900000);
  (void)far.sync(0);
  (void)far.seal();              // the group with the sync: lost
  RamFreshnessStore late_store;  // no history
  RxChecker late{test_bus_key(), late_store, Node::Autopilot};
  (void)late.check(far.sync(3));
  (void)late.check(far.depth(1.0f));
  CHECK_EQUAL(RxStatus::kSkippedCounter, late.check(far.seal().seal()));
}

TEST(RxChecker, CountersWrapFrom15To0AndTheFreshnessBitsCarryOn) {
  for (std::uint32_t tick = 0; tick < 40; ++tick) {
    EXPECT_STATUS(RxStatus::kOk, genuine_tick(tick));
  }
  LONGS_EQUAL(121, checker.counters().accepted);  // and the first group's NAV_FRESHNESS
  LONGS_EQUAL(0, checker.counters().rejected());
  LONGS_EQUAL(40u, checker.last_value(Stream::Nav));
}

TEST(RxChecker, AStrangersSyncWithAMatchingCrcAndAJumpedCounterMovesNothing) {
  // Issue 13: a garbage SYNC whose CRC matched arrived just before the genuine SYNC 198 and
  // became the new reference; the genuine one was refused and the node never ticked.
  for (std::uint32_t tick = 190; tick < 198; ++tick) {
    EXPECT_STATUS(RxStatus::kOk, genuine_tick(tick));
  }
  const std::uint8_t next = sim.tx.next_counter(ids::kSync);
  const auto jumped = static_cast<std::uint8_t>((next + 5) & 0x0F);
  EXPECT_STATUS(RxStatus::kPending, give(well_formed(ids::kSync, 6, 0x1234567800000ull, jumped)));
  EXPECT_STATUS(RxStatus::kOk, genuine_tick(198));
  LONGS_EQUAL(198, released_tick());
  LONGS_EQUAL(1, checker.counters().unsealed);  // the stranger's frame, dropped
  EXPECT_STATUS(RxStatus::kOk, genuine_tick(199));
  LONGS_EQUAL(199, released_tick());
}

TEST(RxChecker, AStrangersFrameWithTheNextCounterDoesNotTakeTheGenuinesPlace) {
  EXPECT_STATUS(RxStatus::kOk, genuine_tick(10));
  // Before the genuine frames: a SYNC and a NAV_DEPTH with the very counters they will
  // carry, correct CRCs, other content.
  const std::uint8_t sync_counter = sim.tx.next_counter(ids::kSync);
  const std::uint8_t depth_counter = sim.tx.next_counter(ids::kNavDepth);
  EXPECT_STATUS(RxStatus::kPending,
                give(well_formed(ids::kSync, 6, std::uint64_t{9999} << 16, sync_counter)));
  EXPECT_STATUS(RxStatus::kPending,
                give(well_formed(ids::kNavDepth, 5, std::uint64_t{777777} << 16, depth_counter)));
  EXPECT_STATUS(RxStatus::kOk, genuine_tick(11));  // the genuine ones are no repeats
  LONGS_EQUAL(11, released_tick());
  const Decoded<NavDepth> depth = decode<NavDepth>(checker.committed()[1]);
  CHECK_TRUE(depth.ok());
  DOUBLES_EQUAL(1.0, depth.message.depth_m, 1e-6);
  LONGS_EQUAL(2, checker.counters().unsealed);
  EXPECT_STATUS(RxStatus::kOk, genuine_tick(12));
}

TEST(RxChecker, ACommittedFrameDecodesAsTheCheckedFrameDoes) {
  // decode<M>(CommittedFrame) skips the CRC and range checks that check() made: it must give
  // exactly what decoding the same frame with every check gives.
  EXPECT_STATUS(RxStatus::kPending, give(sim.sync(41)));
  EXPECT_STATUS(RxStatus::kPending, give(sim.depth(12.345f)));
  EXPECT_STATUS(RxStatus::kOk, give(sim.seal()));
  const CommittedFrame& sync = checker.committed()[0];
  const CommittedFrame& depth = checker.committed()[1];
  const Decoded<Sync> fast_sync = decode<Sync>(sync);
  const Decoded<Sync> full_sync = decode<Sync>(sync.frame());
  CHECK_TRUE(fast_sync.ok() && full_sync.ok());
  LONGS_EQUAL(41, fast_sync.message.tick);
  LONGS_EQUAL(full_sync.counter, fast_sync.counter);
  const Decoded<NavDepth> fast_depth = decode<NavDepth>(depth);
  const Decoded<NavDepth> full_depth = decode<NavDepth>(depth.frame());
  CHECK_TRUE(fast_depth.ok() && full_depth.ok());
  CHECK_EQUAL(full_depth.message.depth_m, fast_depth.message.depth_m);
  CHECK_EQUAL(full_depth.message.valid, fast_depth.message.valid);
  // The id still decides: a committed SYNC is no NAV_DEPTH, and an empty one is nothing.
  CHECK_EQUAL(RxStatus::kUnknownId, decode<NavDepth>(sync).status);
  CHECK_EQUAL(RxStatus::kUnknownId, decode<Sync>(CommittedFrame{}).status);
}

TEST(RxChecker, AStrangersFrameAloneIsNeverReleased) {
  EXPECT_STATUS(RxStatus::kOk, genuine_tick(10));
  // The genuine SYNC 11 is lost; a stranger's SYNC with its counter arrives instead.
  const CanFrame lost = sim.sync(11);
  EXPECT_STATUS(RxStatus::kPending, give(well_formed(ids::kSync, 6, std::uint64_t{12345} << 16,
                                                     e2e::counter_of(lost))));
  EXPECT_STATUS(RxStatus::kPending, give(sim.depth(1.0f)));
  EXPECT_STATUS(RxStatus::kBadSeal, give(sim.seal()));
  LONGS_EQUAL(0, checker.committed().size());
  // The next tick goes through.
  EXPECT_STATUS(RxStatus::kOk, genuine_tick(12));
  LONGS_EQUAL(12, released_tick());
}

TEST(RxChecker, AGenuineFrameWithOneBitFlippedIsNeverReleased) {
  EXPECT_STATUS(RxStatus::kOk, genuine_tick(1));
  // Every bit of NAV_DEPTH's payload (the CRC made right again, as a stranger can): the tag
  // tells.
  for (unsigned bit = 12; bit < 40; ++bit) {
    CanFrame depth = sim.depth(1.0f);
    depth.data[bit / 8] = static_cast<std::uint8_t>(depth.data[bit / 8] ^ (1u << (bit % 8)));
    depth.data[0] = reference::e2e_crc(depth);
    // Held, or refused for its range or (every 16th group) its counter's repeat.
    CHECK(give(depth) != RxStatus::kOk);
    CHECK(give(sim.sync(2)) != RxStatus::kOk);
    EXPECT_STATUS(RxStatus::kBadSeal, give(sim.seal()));
  }
  EXPECT_STATUS(RxStatus::kOk, genuine_tick(3));
}

TEST(RxChecker, TheWrongKeyNeverPassesAndMovesNothing) {
  EXPECT_STATUS(RxStatus::kOk, genuine_tick(1));
  const auv::crypto::CmacKey other(auv::test::kOtherBusKeyBytes);
  Sender impostor(other, sim.store);  // even the genuine stream's freshness, another key
  for (std::uint32_t tick = 0; tick < 20; ++tick) {
    CHECK(give(impostor.sync(500 + tick)) != RxStatus::kOk);
    CHECK(give(impostor.depth(9.0f)) != RxStatus::kOk);
    const RxStatus status = give(impostor.seal());
    CHECK(status == RxStatus::kBadSeal || status == RxStatus::kRepeatedCounter);
    CHECK_EQUAL(0, checker.committed().size());
  }
  LONGS_EQUAL(0, checker.counters().accepted - 4);  // only the genuine first group
  LONGS_EQUAL(1u, checker.last_value(Stream::Nav));
}

TEST(RxChecker, TheFramesOfAGroupWhoseSealWasLostDoNotStandInForTheNext) {
  const auto group = [&](bool seal_arrives) {
    EXPECT_STATUS(RxStatus::kPending, give(sim.tx.encode(NavPosition{1.0f, 2.0f, true}).frame));
    EXPECT_STATUS(RxStatus::kPending,
                  give(sim.tx.encode(NavAttitude{0.0f, 0.0f, 1.0f, true}).frame));
    const SealFrames seal = sim.seal();
    return seal_arrives ? give(seal) : RxStatus::kPending;
  };
  EXPECT_STATUS(RxStatus::kOk, group(true));
  (void)group(false);
  EXPECT_STATUS(RxStatus::kOk, group(true));
  LONGS_EQUAL(2, checker.counters().unsealed);
  EXPECT_STATUS(RxStatus::kOk, group(true));
}

TEST(RxChecker, AForgedSealMovesNothing) {
  EXPECT_STATUS(RxStatus::kOk, genuine_tick(1));
  EXPECT_STATUS(RxStatus::kPending, give(sim.sync(2)));
  EXPECT_STATUS(RxStatus::kPending, give(sim.depth(1.0f)));
  // Correct CRC, the next value's counter and bits, members SYNC + NAV_DEPTH, a made-up tag.
  const std::uint32_t next = sim.tx.next_value(Stream::Nav);
  const std::uint64_t word = (std::uint64_t{0xC0FFEE11} << 32) | (std::uint64_t{0x05} << 16) |
                             (std::uint64_t{(next >> 4) & 0xFu} << 12);
  EXPECT_STATUS(RxStatus::kBadSeal,
                give(well_formed(ids::kNavSeal, 8, word, static_cast<std::uint8_t>(next & 15))));
  LONGS_EQUAL(2, checker.held());
  EXPECT_STATUS(RxStatus::kOk, give(sim.seal()));  // same value: not taken by the forgery
  LONGS_EQUAL(2, released_tick());
}

TEST(RxChecker, ARepeatedGroupIsRejectedAndReleasesNothingTwice) {
  EXPECT_STATUS(RxStatus::kOk, genuine_tick(4));
  const CanFrame sync = sim.sync(5);
  const CanFrame depth = sim.depth(1.0f);
  const SealFrames seal = sim.seal();
  EXPECT_STATUS(RxStatus::kPending, give(sync));
  EXPECT_STATUS(RxStatus::kPending, give(depth));
  EXPECT_STATUS(RxStatus::kOk, give(seal));
  // The members are held (the last group's counter may be a restarted sender's, whose seal
  // carries a sync); the seal with the last group's bits and no sync is a repeat.
  EXPECT_STATUS(RxStatus::kPending, give(sync));
  EXPECT_STATUS(RxStatus::kPending, give(depth));
  EXPECT_STATUS(RxStatus::kRepeatedCounter, give(seal));
  LONGS_EQUAL(0, checker.committed().size());
  LONGS_EQUAL(1, checker.counters().repeated_counter);
  EXPECT_STATUS(RxStatus::kOk, genuine_tick(6));
  LONGS_EQUAL(6, released_tick());
  LONGS_EQUAL(2, checker.counters().unsealed);  // the played-back members, dropped
}

TEST(RxChecker, ARecordingPlayedBackLaterIsNeverAccepted) {
  // Record 40 genuine groups while they are accepted, then play every one back, in order
  // and out of it, later in the stream: stale freshness, or (counter and bits looking new)
  // a tag over another value.
  std::vector<std::vector<CanFrame>> recorded;
  for (std::uint32_t tick = 0; tick < 40; ++tick) {
    // (Depths that differ from the genuine ticks' below: a byte-identical copy of a held
    // frame is refused as one, though the seal then finds the group all the same.)
    std::vector<CanFrame> g{sim.sync(tick), sim.depth(2.0f + static_cast<float>(tick))};
    const SealFrames seal = sim.seal();
    g.insert(g.end(), seal.begin(), seal.end());
    RxStatus status = RxStatus::kUnknownId;
    for (const CanFrame& f : g) {
      status = give(f);
    }
    CHECK_EQUAL(RxStatus::kOk, status);
    recorded.push_back(g);
  }
  const std::uint32_t accepted = checker.counters().accepted;
  for (int pass = 0; pass < 2; ++pass) {
    for (std::size_t i = 0; i < recorded.size(); ++i) {
      const auto& g = recorded[pass == 0 ? i : recorded.size() - 1 - i];
      for (const CanFrame& f : g) {
        CHECK(give(f) != RxStatus::kOk);
      }
    }
    EXPECT_STATUS(RxStatus::kOk, genuine_tick(100 + static_cast<std::uint32_t>(pass)));
  }
  LONGS_EQUAL(accepted + 6, checker.counters().accepted);  // the two genuine ticks only
}

TEST(RxChecker, ACopyOfAHeldFrameIsRejected) {
  const CanFrame sync = sim.sync(5);
  EXPECT_STATUS(RxStatus::kPending, give(sync));
  EXPECT_STATUS(RxStatus::kRepeatedCounter, give(sync));
  EXPECT_STATUS(RxStatus::kPending, give(sim.depth(1.0f)));
  EXPECT_STATUS(RxStatus::kOk, give(sim.seal()));
  LONGS_EQUAL(0, checker.counters().unsealed);
}

TEST(RxChecker, LostGroupsWithinTheWindowAreBridged) {
  EXPECT_STATUS(RxStatus::kOk, genuine_tick(1));
  for (unsigned lost = 0; lost < 120; ++lost) {  // 12 s of a 10 Hz stream
    (void)sim.sync(0);
    (void)sim.seal();
  }
  EXPECT_STATUS(RxStatus::kOk, genuine_tick(4));
  LONGS_EQUAL(122u, checker.last_value(Stream::Nav));
  LONGS_EQUAL(0, checker.counters().skipped_counter);
}

TEST(RxChecker, ASenderThatRestartsOnItsStoreGoesOnAtItsReserve) {
  for (std::uint32_t tick = 0; tick < 9; ++tick) {
    EXPECT_STATUS(RxStatus::kOk, genuine_tick(tick));
  }
  Sender restarted(test_bus_key(), sim.store);  // the same store: values from the reserve
  EXPECT_STATUS(RxStatus::kPending, give(restarted.sync(0)));
  EXPECT_STATUS(RxStatus::kPending, give(restarted.depth(1.0f)));
  EXPECT_STATUS(RxStatus::kOk, give(restarted.seal()));
  LONGS_EQUAL(0, released_tick());
  LONGS_EQUAL(1u + freshness::kSenderReserve, checker.last_value(Stream::Nav));
}

TEST(RxChecker, ASenderThatLostItsStoreIsAskedToMoveOnAndIsFollowedAfterItsSync) {
  for (std::uint32_t tick = 0; tick < 9; ++tick) {
    EXPECT_STATUS(RxStatus::kOk, genuine_tick(tick));
  }
  CHECK_FALSE(checker.request(Stream::Nav).has_value());
  Sender wiped;  // values from 1 again: stale
  EXPECT_STATUS(RxStatus::kPending, give(wiped.sync(0)));
  EXPECT_STATUS(RxStatus::kPending, give(wiped.depth(1.0f)));
  const RxStatus first = give(wiped.seal());
  CHECK(first == RxStatus::kSkippedCounter || first == RxStatus::kRepeatedCounter ||
        first == RxStatus::kBadSeal);
  EXPECT_STATUS(RxStatus::kPending, give(wiped.sync(1)));
  EXPECT_STATUS(RxStatus::kSkippedCounter, give(wiped.seal()));
  // The receiver asks (in its own group) to move on above its last value; the sender does.
  const std::uint32_t floor = checker.request(Stream::Nav).value();
  LONGS_EQUAL(9u, floor);
  wiped.tx.raise(Stream::Nav, floor);
  EXPECT_STATUS(RxStatus::kPending, give(wiped.sync(2)));
  EXPECT_STATUS(RxStatus::kOk, give(wiped.seal()));
  LONGS_EQUAL(2, released_tick());
  LONGS_EQUAL(10u, checker.last_value(Stream::Nav));
  CHECK_FALSE(checker.request(Stream::Nav).has_value());
}

TEST(RxChecker, AStrangersStaleSealMakesNoRequestAGenuineStaleOneDoes) {
  for (std::uint32_t tick = 0; tick < 5; ++tick) {
    EXPECT_STATUS(RxStatus::kOk, genuine_tick(tick));
  }
  // Without the key: counter and bits of an old value, a made-up tag. Stale, and no evidence
  // that the sender is behind: no request (so no traffic a stranger could call up).
  EXPECT_STATUS(RxStatus::kPending, give(well_formed(ids::kSync, 6, std::uint64_t{7} << 16, 2)));
  const std::uint64_t word = (std::uint64_t{0xABCDEF01} << 32) | (std::uint64_t{0x01} << 16);
  EXPECT_STATUS(RxStatus::kSkippedCounter, give(well_formed(ids::kNavSeal, 8, word, 2)));
  CHECK_FALSE(checker.request(Stream::Nav).has_value());
  // A genuine sender behind (its store lost): its tag holds with its own, older value.
  Sender wiped;
  (void)give(wiped.sync(0));
  EXPECT_STATUS(RxStatus::kSkippedCounter, give(wiped.seal()));
  LONGS_EQUAL(5u, checker.request(Stream::Nav).value());
}

TEST(RxChecker, AReceiverThatRebootsTakesWhatItMayHaveSeenAsSeen) {
  std::vector<CanFrame> recorded;
  for (std::uint32_t tick = 0; tick < 30; ++tick) {
    recorded = {sim.sync(tick)};
    const SealFrames seal = sim.seal();
    recorded.insert(recorded.end(), seal.begin(), seal.end());
    for (const CanFrame& f : recorded) {
      (void)give(f);
    }
  }
  RxChecker rebooted{test_bus_key(), store, Node::Autopilot};  // the same store
  for (const CanFrame& f : recorded) {  // the last group again, just after the reboot
    CHECK(rebooted.check(f) != RxStatus::kOk);
  }
  // The genuine stream goes on below the rebooted floor until the sender is asked on.
  const std::uint32_t floor = rebooted.request(Stream::Nav).value();
  CHECK(floor >= 30u);
  sim.tx.raise(Stream::Nav, floor);
  (void)rebooted.check(sim.sync(31));
  RxStatus status = RxStatus::kUnknownId;
  for (const CanFrame& f : sim.seal()) {
    status = rebooted.check(f);
  }
  CHECK_EQUAL(RxStatus::kOk, status);
  LONGS_EQUAL(floor + 1, rebooted.last_value(Stream::Nav));
}

TEST(RxChecker, AnotherSenderWithTheKeysFreshnessFromItsOwnStoreNeverTakesOver) {
  // A second sender with the key (a test bench left on the bus) but its own store: its
  // values are stale once the genuine stream is ahead, and no seal of it moves anything.
  for (std::uint32_t tick = 0; tick < 40; ++tick) {
    EXPECT_STATUS(RxStatus::kOk, genuine_tick(tick));
  }
  Sender other;
  for (std::uint32_t tick = 0; tick < 30; ++tick) {
    EXPECT_STATUS(RxStatus::kPending, give(other.sync(5000 + tick)));
    EXPECT_STATUS(RxStatus::kPending, give(other.depth(9.0f)));
    CHECK(give(other.seal()) != RxStatus::kOk);
    EXPECT_STATUS(RxStatus::kOk, genuine_tick(40 + tick));
    LONGS_EQUAL(40 + tick, released_tick());
  }
}

TEST(RxChecker, FramesThatFailAStatelessCheckMoveNothing) {
  EXPECT_STATUS(RxStatus::kOk, genuine_tick(1));
  CanFrame sync = sim.sync(2);
  CanFrame bad = sync;
  bad.data[3] ^= 0x10;
  EXPECT_STATUS(RxStatus::kBadCrc, give(bad));
  bad = sync;
  bad.dlc = 8;
  EXPECT_STATUS(RxStatus::kWrongDlc, give(bad));
  // NAV_DEPTH raw 0xFFFFFF is above 11000 m, with the next counter and a correct CRC.
  const std::uint8_t counter = sim.tx.next_counter(ids::kNavDepth);
  EXPECT_STATUS(RxStatus::kOutOfRange,
                give(well_formed(ids::kNavDepth, 5, std::uint64_t{0xFFFFFF} << 16, counter)));
  LONGS_EQUAL(0, checker.held());
  EXPECT_STATUS(RxStatus::kPending, give(sync));
  EXPECT_STATUS(RxStatus::kPending, give(sim.depth(1.0f)));  // that very counter: no repeat
  EXPECT_STATUS(RxStatus::kOk, give(sim.seal()));
  LONGS_EQUAL(2, released_tick());
}

TEST(RxChecker, StrangersFramesPushOutOnlyTheOldestHeldFrames) {
  EXPECT_STATUS(RxStatus::kOk, genuine_tick(1));
  const auto strangers = [&](unsigned n, unsigned salt) {
    for (unsigned i = 0; i < n; ++i) {
      const std::uint64_t word = std::uint64_t{(salt * 64 + i) & 0xFFu} << 16;  // path_id
      EXPECT_STATUS(RxStatus::kPending, give(well_formed(ids::kCmdPath, 4, word, i & 0x0F)));
    }
  };
  // Room for the group and the strangers: it goes through.
  EXPECT_STATUS(RxStatus::kPending, give(sim.sync(2)));
  EXPECT_STATUS(RxStatus::kPending, give(sim.depth(1.0f)));
  strangers(RxChecker::kStageCapacity - 2, 1);
  EXPECT_STATUS(RxStatus::kOk, give(sim.seal()));
  // A flood between the frames and their seal pushes them out: a bad seal, counted.
  EXPECT_STATUS(RxStatus::kPending, give(sim.sync(3)));
  EXPECT_STATUS(RxStatus::kPending, give(sim.depth(1.0f)));
  strangers(RxChecker::kStageCapacity, 2);
  EXPECT_STATUS(RxStatus::kBadSeal, give(sim.seal()));
  CHECK(checker.counters().unsealed >= 2);
  EXPECT_STATUS(RxStatus::kOk, genuine_tick(4));  // and the stream goes on
}

TEST(RxChecker, StrangersFramesNoNextSealCanCarryFallOutFirst) {
  EXPECT_STATUS(RxStatus::kOk, genuine_tick(1));
  EXPECT_STATUS(RxStatus::kPending, give(sim.sync(2)));
  EXPECT_STATUS(RxStatus::kPending, give(sim.depth(1.0f)));
  // Well-formed NAV_POSITION frames whose counter is 8 past the group's, as many as are
  // held after the group's frames while they are kept (kKeptArrivals, twice the stage):
  // no seal soon can carry them, so they push out each other, not the group.
  const auto far = static_cast<std::uint8_t>((sim.tx.next_counter(ids::kNavPosition) + 8) & 0x0F);
  for (std::uint64_t i = 0; i + 2 < RxChecker::kKeptArrivals; ++i) {
    EXPECT_STATUS(RxStatus::kPending, give(well_formed(ids::kNavPosition, 8, i << 16, far)));
  }
  EXPECT_STATUS(RxStatus::kOk, give(sim.seal()));
  LONGS_EQUAL(2, released_tick());
  // A longer flood outlasts that: the group's frames, no longer kept, are the oldest and
  // fall out (a denial of service, docs/security.md), and the stream goes on.
  EXPECT_STATUS(RxStatus::kPending, give(sim.sync(3)));
  EXPECT_STATUS(RxStatus::kPending, give(sim.depth(1.0f)));
  for (std::uint64_t i = 0; i < RxChecker::kKeptArrivals + RxChecker::kStageCapacity; ++i) {
    EXPECT_STATUS(RxStatus::kPending,
                  give(well_formed(ids::kNavPosition, 8, (i + 100) << 16, far)));
  }
  EXPECT_STATUS(RxStatus::kBadSeal, give(sim.seal()));
  EXPECT_STATUS(RxStatus::kOk, genuine_tick(4));
}

TEST(RxChecker, LookAlikesHeldBeforeTheGenuineFramesCostOneTag) {
  EXPECT_STATUS(RxStatus::kOk, genuine_tick(1));
  // 7 look-alikes each of SYNC, NAV_POSITION and NAV_DEPTH with the right counters, then
  // the genuine three: 8 x 8 x 8 = 512 choices, more than kMaxChoices; the genuine frames
  // are the newest of each member, so the first choice tried.
  const std::uint8_t sync_counter = sim.tx.next_counter(ids::kSync);
  const std::uint8_t position_counter = sim.tx.next_counter(ids::kNavPosition);
  const std::uint8_t depth_counter = sim.tx.next_counter(ids::kNavDepth);
  for (std::uint64_t i = 0; i < 7; ++i) {
    const std::uint64_t word = (1000 + i) << 16;
    EXPECT_STATUS(RxStatus::kPending, give(well_formed(ids::kSync, 6, word, sync_counter)));
    EXPECT_STATUS(RxStatus::kPending,
                  give(well_formed(ids::kNavPosition, 8, word, position_counter)));
    EXPECT_STATUS(RxStatus::kPending, give(well_formed(ids::kNavDepth, 5, word, depth_counter)));
  }
  EXPECT_STATUS(RxStatus::kPending, give(sim.tx.encode(NavPosition{1.0f, 2.0f, true}).frame));
  const std::uint32_t before = checker.counters().tags_tried;
  EXPECT_STATUS(RxStatus::kOk, genuine_tick(2));
  LONGS_EQUAL(2, released_tick());
  LONGS_EQUAL(1, checker.counters().tags_tried - before);
  LONGS_EQUAL(21, checker.counters().unsealed);  // the look-alikes, dropped with the commit
}

TEST(RxChecker, TooManyWellFormedCandidatesAfterTheGenuineFramesMakeABadSeal) {
  EXPECT_STATUS(RxStatus::kOk, genuine_tick(1));
  // The genuine SYNC, NAV_POSITION and NAV_DEPTH, then 7 look-alikes of each with the right
  // counters (a stranger who answers every genuine frame at once): 512 choices, the genuine
  // one the last, beyond the kMaxChoices tried. Refused: a denial of service, not a forgery.
  const std::uint8_t sync_counter = sim.tx.next_counter(ids::kSync);
  const std::uint8_t position_counter = sim.tx.next_counter(ids::kNavPosition);
  const std::uint8_t depth_counter = sim.tx.next_counter(ids::kNavDepth);
  EXPECT_STATUS(RxStatus::kPending, give(sim.sync(2)));
  EXPECT_STATUS(RxStatus::kPending, give(sim.tx.encode(NavPosition{1.0f, 2.0f, true}).frame));
  EXPECT_STATUS(RxStatus::kPending, give(sim.depth(1.0f)));
  for (std::uint64_t i = 0; i < 7; ++i) {
    const std::uint64_t word = (1000 + i) << 16;
    EXPECT_STATUS(RxStatus::kPending, give(well_formed(ids::kSync, 6, word, sync_counter)));
    EXPECT_STATUS(RxStatus::kPending,
                  give(well_formed(ids::kNavPosition, 8, word, position_counter)));
    EXPECT_STATUS(RxStatus::kPending, give(well_formed(ids::kNavDepth, 5, word, depth_counter)));
  }
  const std::uint32_t before = checker.counters().tags_tried;
  EXPECT_STATUS(RxStatus::kBadSeal, give(sim.seal()));
  LONGS_EQUAL(RxChecker::kMaxChoices, checker.counters().tags_tried - before);
  EXPECT_STATUS(RxStatus::kOk, genuine_tick(3));  // the next tick, with no look-alikes
}

TEST(RxChecker, RejectsAWrongDlcAndCountsIt) {
  CanFrame frame = encode(NavPosition{}, 0).frame;
  frame.dlc = 7;
  EXPECT_STATUS(RxStatus::kWrongDlc, give(frame));
  frame.dlc = 0;
  EXPECT_STATUS(RxStatus::kWrongDlc, give(frame));
  frame.dlc = 15;  // a DLC code above 8 from a broken driver
  EXPECT_STATUS(RxStatus::kWrongDlc, give(frame));
  LONGS_EQUAL(3, checker.counters().wrong_dlc);
  LONGS_EQUAL(0, checker.counters().accepted);
}

TEST(RxChecker, RejectsABadCrcAndCountsIt) {
  CanFrame frame = encode(NavBodyRates{}, 2).frame;
  frame.data[5] ^= 0x20;  // one payload bit
  EXPECT_STATUS(RxStatus::kBadCrc, give(frame));
  frame = encode(NavBodyRates{}, 2).frame;
  frame.data[0] ^= 0x01;  // the CRC byte itself
  EXPECT_STATUS(RxStatus::kBadCrc, give(frame));
  frame = encode(NavBodyRates{}, 2).frame;
  frame.data[1] ^= 0x01;  // the counter
  EXPECT_STATUS(RxStatus::kBadCrc, give(frame));
  LONGS_EQUAL(3, checker.counters().bad_crc);
}

TEST(RxChecker, AFrameUnderAnotherIdFailsTheCrc) {
  // Same DLC, valid-looking payload, but the data id in the CRC differs (masquerade).
  CanFrame frame = encode(NavBodyVelocity{}, 0).frame;
  frame.id = ids::kNavBodyRates;
  EXPECT_STATUS(RxStatus::kBadCrc, give(frame));
  LONGS_EQUAL(1, checker.counters().bad_crc);
}

TEST(RxChecker, RejectsOutOfRangeRawValuesAndCountsThem) {
  // yaw raw 31417 = 3.1417 rad, one step above the maximum 3.1416 (bits 48..63).
  const std::uint64_t yaw = std::uint64_t{31417} << 48;
  EXPECT_STATUS(RxStatus::kOutOfRange, give(well_formed(ids::kNavAttitude, 8, yaw, 0)));
  // yaw raw -31417 (0x8547 in 16 bits), one step below the minimum.
  const std::uint64_t yaw_low = std::uint64_t{0x8547} << 48;
  EXPECT_STATUS(RxStatus::kOutOfRange, give(well_formed(ids::kNavAttitude, 8, yaw_low, 1)));
  // CMD_MODE mode 0 and 4 are no modes (valid 1..3, bits 16..23).
  EXPECT_STATUS(RxStatus::kOutOfRange, give(well_formed(ids::kCmdMode, 3, 0, 0)));
  EXPECT_STATUS(RxStatus::kOutOfRange,
                give(well_formed(ids::kCmdMode, 3, std::uint64_t{4} << 16, 1)));
  // NODE_STATUS mode 5 (valid 0..4, bits 12..15).
  EXPECT_STATUS(RxStatus::kOutOfRange,
                give(well_formed(ids::kNodeStatus, 8, std::uint64_t{5} << 12, 0)));
  // CMD_PARAM value NaN (0x7FC00000 at bits 24..55) and +inf (0x7F800000).
  EXPECT_STATUS(RxStatus::kOutOfRange,
                give(well_formed(ids::kCmdParam, 7, std::uint64_t{0x7FC00000} << 24, 0)));
  EXPECT_STATUS(RxStatus::kOutOfRange,
                give(well_formed(ids::kCmdParam, 7, std::uint64_t{0x7F800000} << 24, 1)));
  // A seal naming no member, or a member its group does not have (NAV_SEAL has 9).
  EXPECT_STATUS(RxStatus::kOutOfRange, give(well_formed(ids::kNavSeal, 8, 0, 0)));
  EXPECT_STATUS(RxStatus::kOutOfRange,
                give(well_formed(ids::kNavSeal, 8, std::uint64_t{0x200} << 24, 0)));
  LONGS_EQUAL(9, checker.counters().out_of_range);
  LONGS_EQUAL(0, checker.counters().accepted);
}

TEST(RxChecker, TheLimitsThemselvesAreInRange) {
  const std::uint64_t yaw = std::uint64_t{31416} << 48;
  EXPECT_STATUS(RxStatus::kPending, give(well_formed(ids::kNavAttitude, 8, yaw, 0)));
  EXPECT_STATUS(RxStatus::kPending, give(well_formed(ids::kCmdMode, 3, std::uint64_t{3} << 16, 0)));
}

TEST(RxChecker, RejectsUnknownIdsAndCountsThem) {
  EXPECT_STATUS(RxStatus::kUnknownId, give(CanFrame{0x123, 8, {}}));
  EXPECT_STATUS(RxStatus::kUnknownId, give(CanFrame{0x7FF, 0, {}}));
  // Beyond 11 bits, even when the low 11 bits are a known id.
  EXPECT_STATUS(RxStatus::kUnknownId, give(CanFrame{0x880, 6, {}}));
  EXPECT_STATUS(RxStatus::kUnknownId, give(CanFrame{0x1FFFFFFF, 8, {}}));
  LONGS_EQUAL(4, checker.counters().unknown_id);
}

TEST(RxChecker, GroupsArePerSeal) {
  // A command and its CMD_SEAL between a tick's frames and its NAV_SEAL.
  EXPECT_STATUS(RxStatus::kPending, give(sim.sync(1)));
  EXPECT_STATUS(RxStatus::kPending, give(sim.tx.encode(CmdMode{ModeRequest::Run}).frame));
  EXPECT_STATUS(RxStatus::kOk, give(sim.tx.seal(ids::kCmdSeal)));
  LONGS_EQUAL(2, checker.committed().size());  // and the command stream's first sync
  LONGS_EQUAL(ids::kCmdMode, checker.committed()[0].frame().id);
  EXPECT_STATUS(RxStatus::kPending, give(sim.depth(1.0f)));
  EXPECT_STATUS(RxStatus::kOk, give(sim.seal()));
  LONGS_EQUAL(3, checker.committed().size());
}

TEST(RxChecker, ResynchroniseDropsHeldFramesAndKeepsTheFreshness) {
  EXPECT_STATUS(RxStatus::kOk, genuine_tick(1));
  const CanFrame sync = sim.sync(2);
  const SealFrames seal = sim.seal();
  EXPECT_STATUS(RxStatus::kPending, give(sync));
  EXPECT_STATUS(RxStatus::kOk, give(seal));
  EXPECT_STATUS(RxStatus::kPending, give(sim.sync(3)));
  checker.resynchronise();
  LONGS_EQUAL(0, checker.held());
  LONGS_EQUAL(1, checker.counters().unsealed);
  CHECK(give(sync) != RxStatus::kOk);  // a replay is still refused
  CHECK(give(seal) != RxStatus::kOk);
  EXPECT_STATUS(RxStatus::kOk, genuine_tick(4));
}

TEST(RxChecker, AStoreThatCannotBeWrittenRefusesTheGroupAndCountsIt) {
  auv::test::FailingFreshnessStore read_only(auv::hal::FreshnessStatus::kMissing,
                                             auv::hal::FreshnessStatus::kIoError);
  RxChecker stuck{test_bus_key(), read_only, Node::Autopilot};
  (void)stuck.check(sim.sync(1));
  RxStatus status = RxStatus::kUnknownId;
  std::uint32_t given = 1;
  for (const CanFrame& f : sim.seal()) {
    status = stuck.check(f);
    ++given;
  }
  CHECK_EQUAL(RxStatus::kBadSeal, status);
  LONGS_EQUAL(1, stuck.counters().store_failed);
  LONGS_EQUAL(1, stuck.counters().bad_seal);  // counted once, as a bad seal
  LONGS_EQUAL(0, stuck.counters().accepted);
  const RxCounters& c = stuck.counters();
  LONGS_EQUAL(given, c.accepted + c.rejected() + stuck.held());
}

TEST(RxChecker, TheReportCountsModulo65536) {
  RxCounters c;
  c.bad_crc = 70000;  // 70000 - 65536
  c.unsealed = 65535;
  c.accepted = 131072 + 5;
  const RxReport r = rx_report(c);
  LONGS_EQUAL(4464, r.errors.bad_crc);
  LONGS_EQUAL(65535, r.content.unsealed);
  LONGS_EQUAL(5, r.sequence.accepted);
  const Decoded<NodeRxErrors> decoded = decode<NodeRxErrors>(encode(r.errors, 0).frame);
  CHECK_TRUE(decoded.ok());
  LONGS_EQUAL(4464, decoded.message.bad_crc);
}

TEST(RxChecker, TheFirstGroupAfterASendersRebootIsTakenWhateverItsCounter) {
  // A review of version 7: when the restarted sender's first counter equalled the last
  // accepted one (1 in 16), its members were refused as repeats and the stream waited 64
  // groups for the next sync. Every alignment:
  for (std::uint32_t before = 1; before <= 16; ++before) {
    RamFreshnessStore rx_store;
    RxChecker rx{test_bus_key(), rx_store, Node::Autopilot};
    RamFreshnessStore tx_store;
    {
      Sender tx(test_bus_key(), tx_store);
      for (std::uint32_t t = 0; t < before; ++t) {
        (void)rx.check(tx.sync(t));
        (void)rx.check(tx.depth(1.0f));
        for (const CanFrame& f : tx.seal()) {
          (void)rx.check(f);
        }
      }
    }
    Sender restarted(test_bus_key(), tx_store);  // on its stored reserve, a sync first
    (void)rx.check(restarted.sync(77));
    (void)rx.check(restarted.depth(1.0f));
    RxStatus status = RxStatus::kUnknownId;
    for (const CanFrame& f : restarted.seal()) {
      status = rx.check(f);
    }
    CHECK_EQUAL(RxStatus::kOk, status);
  }
}
