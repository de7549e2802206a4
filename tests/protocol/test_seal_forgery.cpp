// Forgeries of seals that a reader of docs/protocol.md can build without the key, as a
// review of protocol version 7 built them: look-alike members with the group's very
// counter (correct CRCs, values in range) and forged *_FRESHNESS syncs, held before a
// forged seal with a random tag. What must hold: a seal costs at most kMaxChoices tags
// whatever a stranger holds (so a forgery succeeds with probability at most 2^-24), no
// forgery is accepted or moves the stream, and the genuine group still goes through.
#include <cstdint>
#include <random>

#include "firmware/protocol/bits.hpp"
#include "firmware/protocol/messages.hpp"
#include "firmware/protocol/rx_checker.hpp"
#include "firmware/protocol/seal.hpp"
#include "firmware/protocol/table.hpp"
#include "hal/loopback/ram_freshness_store.hpp"
#include "tests/protocol/test_support.hpp"
#include "tests/support/bus_key.hpp"

// After the standard headers: CppUTest's leak checks redefine new.
#include <CppUTest/TestHarness.h>

using namespace auv::protocol;
using auv::test::Sender;
using auv::test::test_bus_key;
using auv::test::tick_of;
using auv::test::well_formed;

namespace {

/// The member bit of message `id` in its seal's member mask.
std::uint16_t member_bit(std::uint16_t id) {
  return static_cast<std::uint16_t>(1u << seal::kPlaces[message_index(id)].position);
}

/// A NAV_SEAL a stranger builds: the next value's 8 bits (counter and bits 4..7), the
/// members it names, a tag of its choice.
CanFrame forged_seal(std::uint32_t value, std::uint16_t members, std::uint32_t tag) {
  const std::uint64_t word = (std::uint64_t{(value >> 4) & 0xFu} << 12) |
                             (std::uint64_t{members} << 16) | (std::uint64_t{tag} << 32);
  return well_formed(ids::kNavSeal, 8, word, static_cast<std::uint8_t>(value & 0xFu));
}

/// A NAV_FRESHNESS sync of `value` with the given counter.
CanFrame forged_sync(std::uint32_t value, std::uint8_t counter) {
  const std::uint64_t word = (std::uint64_t{static_cast<unsigned>(FreshnessKind::Sync)} << 12) |
                             (std::uint64_t{static_cast<unsigned>(Stream::Nav)} << 14) |
                             (std::uint64_t{value} << 16);
  return well_formed(ids::kNavFreshness, 6, word, counter);
}

}  // namespace

TEST_GROUP(SealForgery) {
  auv::hal::RamFreshnessStore store;
  RxChecker checker{test_bus_key(), store, Node::Autopilot};
  Sender sim;
  std::mt19937 rng{20261224};

  RxStatus genuine_tick(std::uint32_t tick) {
    (void)checker.check(sim.sync(tick));
    (void)checker.check(sim.depth(1.0f));
    RxStatus status = RxStatus::kUnknownId;
    for (const CanFrame& f : sim.seal()) {
      status = checker.check(f);
    }
    return status;
  }
  std::uint32_t released_tick() const {
    for (const CanFrame& f : checker.committed()) {
      if (f.id == ids::kSync) {
        return tick_of(f);
      }
    }
    return 0xFFFFFFFFu;
  }
  /// Look-alikes of SYNC and NAV_DEPTH with `counter`, each different.
  void hold_look_alikes(int syncs, int depths, std::uint8_t counter) {
    for (int i = 0; i < syncs; ++i) {
      EXPECT_STATUS(
          RxStatus::kPending,
          checker.check(well_formed(ids::kSync, 6, std::uint64_t(5000 + i) << 16, counter)));
    }
    for (int i = 0; i < depths; ++i) {
      // NAV_DEPTH (DLC 5): the valid flag at bit 12, the depth u24 at 16 (1 mm from -10 m).
      const std::uint64_t word = (std::uint64_t{1} << 12) | (std::uint64_t(1000 + i) << 16);
      EXPECT_STATUS(RxStatus::kPending,
                    checker.check(well_formed(ids::kNavDepth, 5, word, counter)));
    }
  }
};

TEST(SealForgery, TheReviewsAttackCostsAtMostMaxChoicesTagsPerSealAndCommitsNothing) {
  for (std::uint32_t tick = 1; tick <= 5; ++tick) {
    EXPECT_STATUS(RxStatus::kOk, genuine_tick(tick));
  }
  const std::uint32_t last = checker.last_value(Stream::Nav);
  const std::uint32_t next = last + 1;
  const auto counter = static_cast<std::uint8_t>(next & 0xFu);
  // The review's shape: 16 and 13 look-alikes of two members, three forged syncs (one of
  // them the very value the next group will have): the stage's 32 places.
  hold_look_alikes(16, 13, counter);
  for (std::uint32_t v : {next, next + 256, next + 512}) {
    EXPECT_STATUS(RxStatus::kPending, checker.check(forged_sync(v, counter)));
  }
  LONGS_EQUAL(32, checker.held());
  const std::uint16_t two = member_bit(ids::kSync) | member_bit(ids::kNavDepth);
  const std::uint16_t with_sync = two | member_bit(ids::kNavFreshness);
  std::uniform_int_distribution<std::uint32_t> any_tag;
  std::uint32_t most_without_sync = 0;
  std::uint32_t most_with_sync = 0;
  for (int i = 0; i < 400; ++i) {
    const std::uint32_t before = checker.counters().tags_tried;
    const bool names_sync = i % 2 == 1;
    const CanFrame seal = forged_seal(next, names_sync ? with_sync : two, any_tag(rng));
    EXPECT_STATUS(RxStatus::kBadSeal, checker.check(seal));
    const std::uint32_t tried = checker.counters().tags_tried - before;
    std::uint32_t& most = names_sync ? most_with_sync : most_without_sync;
    most = tried > most ? tried : most;
  }
  // 16 x 13 choices, one value each (version 7 as first landed tried up to four values per
  // choice: 832 tags, four times the chance); with the three syncs 624 choices, of which
  // the budget takes kMaxChoices.
  LONGS_EQUAL(16 * 13, most_without_sync);
  LONGS_EQUAL(RxChecker::kMaxChoices, most_with_sync);
  LONGS_EQUAL(400, checker.counters().bad_seal);
  LONGS_EQUAL(last, checker.last_value(Stream::Nav));  // nothing moved
  LONGS_EQUAL(0, checker.counters().accepted - 5 * 3 - 1);
  // The genuine group pushes out the two oldest look-alikes and goes through.
  EXPECT_STATUS(RxStatus::kOk, genuine_tick(6));
  LONGS_EQUAL(6, released_tick());
  LONGS_EQUAL(next, checker.last_value(Stream::Nav));
}

TEST(SealForgery, AStrangersSyncBelowTheGenuineOneDoesNotStandInForIt) {
  // A sender that restarts far ahead of this receiver (its stored reserve, or a request):
  // its first group carries a sync of its value. A stranger who reads the bus knows that
  // value's low bits and holds a sync of a smaller value with the same bits and counter;
  // version 7 as first landed tried only the smallest sync, so the genuine group failed
  // (and every sync after it: the stream stayed blocked).
  sim.tx.raise(Stream::Nav, 1000000);
  const std::uint32_t genuine = 1000001;
  const auto counter = static_cast<std::uint8_t>(genuine & 0xFu);
  EXPECT_STATUS(RxStatus::kPending, checker.check(forged_sync(genuine - 256, counter)));
  EXPECT_STATUS(RxStatus::kPending, checker.check(forged_sync(genuine - 512, counter)));
  EXPECT_STATUS(RxStatus::kOk, genuine_tick(1));
  LONGS_EQUAL(1, released_tick());
  LONGS_EQUAL(genuine, checker.last_value(Stream::Nav));
  LONGS_EQUAL(2, checker.counters().unsealed);  // the stranger's syncs, dropped
  EXPECT_STATUS(RxStatus::kOk, genuine_tick(2));
}

TEST(SealForgery, AForgedSyncWithAForgedSealNeverMovesTheStream) {
  EXPECT_STATUS(RxStatus::kOk, genuine_tick(1));
  const std::uint32_t last = checker.last_value(Stream::Nav);
  // The stranger's own group: a SYNC, a sync far ahead and a seal naming both.
  const std::uint32_t chosen = last + 100000;
  const auto counter = static_cast<std::uint8_t>(chosen & 0xFu);
  std::uniform_int_distribution<std::uint32_t> any_tag;
  for (int i = 0; i < 200; ++i) {
    (void)checker.check(well_formed(ids::kSync, 6, std::uint64_t(9000 + i) << 16, counter));
    (void)checker.check(forged_sync(chosen + 16 * static_cast<std::uint32_t>(i % 8), counter));
    const std::uint16_t members = member_bit(ids::kSync) | member_bit(ids::kNavFreshness);
    CHECK(checker.check(forged_seal(chosen, members, any_tag(rng))) != RxStatus::kOk);
  }
  LONGS_EQUAL(last, checker.last_value(Stream::Nav));
  EXPECT_STATUS(RxStatus::kOk, genuine_tick(2));
  LONGS_EQUAL(last + 1, checker.last_value(Stream::Nav));
}
