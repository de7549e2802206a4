// Cheap ways a stranger could keep a genuine stream out, as a review of this session's
// receive rule found them (each test fails without its mend): a stream out of reach (lost
// for longer than the window, or a sender restarted on its reserve) comes back only at a
// sync group, whose counter none of the next groups' window carries; frames a stranger
// sent just before each sync group, and kept before others, made the sync group's frames
// push out each other. 26 frames per 64 ticks kept it out for good for 13 of 16 counter
// alignments: frames of a stream this side never receives (the node's own outputs, "kept"
// since their stream had no last value), or look-alikes of the next groups' counters.
// Mends: frames of streams this side does not receive are not held; the newest frames, a
// group's worth, are the last to fall out (rx_checker.hpp).
#include <cstdint>

#include "firmware/protocol/bits.hpp"
#include "firmware/protocol/messages.hpp"
#include "firmware/protocol/rx_checker.hpp"
#include "hal/loopback/ram_freshness_store.hpp"
#include "tests/protocol/test_support.hpp"
#include "tests/support/bus_key.hpp"

// After the standard headers: CppUTest's leak checks redefine new.
#include <CppUTest/TestHarness.h>

using namespace auv::protocol;
using auv::hal::RamFreshnessStore;
using auv::test::Sender;
using auv::test::test_bus_key;
using auv::test::well_formed;

namespace {

enum class Junk { kOtherStream, kNavLookAlikes };

/// A six-member NAV group a tick, its values changing with the tick (or, constant: NAV_DEPTH
/// the same bytes whenever its counter comes round), delivered to `rx` when heard; the
/// seal's status.
RxStatus deliver_group(Sender& tx, RxChecker& rx, std::uint32_t tick, bool heard,
                       bool constant_depth = false) {
  const float x = 0.001f * static_cast<float>(tick % 1000);
  const CanFrame group[] = {
      tx.sync(tick),
      tx.depth(constant_depth ? 1.0f : 1.0f + x),
      tx.tx.encode(NavAttitude{x, -x, 2 * x, true}).frame,
      tx.tx.encode(NavBodyVelocity{1.0f + x, x, -x, true}).frame,
      tx.tx.encode(NavBodyRates{x, 0.5f * x, -x, true}).frame,
      tx.tx.encode(NavGroundVelocity{1.0f - x, x, 0.0f, true}).frame,
  };
  RxStatus status = RxStatus::kUnknownId;
  const SealFrames seal = tx.seal();
  if (heard) {
    for (const CanFrame& f : group) {
      (void)rx.check(f);
    }
    for (const CanFrame& f : seal) {
      status = rx.check(f);
    }
  }
  return status;
}

/// Counter alignments (of 16) for which a stream lost for 200 groups is not back within
/// 512 groups while the stranger sends `junk` frames before each sync group.
int blocked_alignments(Junk kind, int junk) {
  int blocked = 0;
  for (std::uint32_t before = 1; before <= 16; ++before) {
    RamFreshnessStore rx_store;
    RxChecker rx{test_bus_key(), rx_store, Node::Autopilot};
    Sender tx;
    std::uint64_t salt = 0;
    for (std::uint32_t t = 0; t < before; ++t) {
      CHECK(deliver_group(tx, rx, t, true) == RxStatus::kOk);
    }
    for (std::uint32_t lost = 0; lost < 200; ++lost) {
      (void)deliver_group(tx, rx, 100 + lost, false);
    }
    int taken = 0;
    for (std::uint32_t t = 1000; t < 1000 + 8 * freshness::kSyncEvery; ++t) {
      if ((tx.tx.next_value(Stream::Nav) & 63u) == 0) {  // the bits on the bus say it syncs
        for (int i = 0; i < junk; ++i) {
          const std::uint64_t word = (++salt & 0xFFFFu) << 16;
          if (kind == Junk::kOtherStream) {
            (void)rx.check(well_formed(ids::kTlmAdaptive, 8, word, 0));
          } else {
            const auto c =
                static_cast<std::uint8_t>((rx.last_value(Stream::Nav) + 1 + i % 3) & 15u);
            (void)rx.check(well_formed(ids::kNavPosition, 8, word, c));
          }
        }
      }
      taken += deliver_group(tx, rx, t, true) == RxStatus::kOk ? 1 : 0;
    }
    blocked += taken == 0 ? 1 : 0;
  }
  return blocked;
}

}  // namespace

TEST_GROUP(StrangerBlocking){};

TEST(StrangerBlocking, FramesOfAStreamThisSideNeverTakesDoNotKeepALostStreamOut) {
  for (int junk : {0, 8, 26}) {
    LONGS_EQUAL(0, blocked_alignments(Junk::kOtherStream, junk));
  }
}

TEST(StrangerBlocking, LookAlikesOfTheNextCountersDoNotKeepALostStreamOut) {
  for (int junk : {0, 8, 26}) {
    LONGS_EQUAL(0, blocked_alignments(Junk::kNavLookAlikes, junk));
  }
}

TEST(StrangerBlocking, AStreamLostForLongerThanTheWindowComesBackAtItsNextSync) {
  // The first review of version 7: after a long loss the refused groups' frames stayed
  // held (those whose counters look like the next groups' were kept before the others), so
  // once they filled the stage each frame of the sync group pushed out the one before it.
  // Every alignment, with values that change every tick, and with a member whose bytes do
  // not (its copies are refused as copies, and the held one stands for them):
  for (const bool constant_depth : {false, true}) {
    for (std::uint32_t before = 1; before <= 16; ++before) {
      RamFreshnessStore rx_store;
      RxChecker rx{test_bus_key(), rx_store, Node::Autopilot};
      Sender tx;
      for (std::uint32_t t = 0; t < before; ++t) {
        EXPECT_STATUS(RxStatus::kOk, deliver_group(tx, rx, t, true, constant_depth));
      }
      for (std::uint32_t lost = 0; lost < 200; ++lost) {  // 20 s of a 10 Hz stream
        (void)deliver_group(tx, rx, 100 + lost, false, constant_depth);
      }
      // Out of reach until its next sync (every 64 groups), then taken, and every one after.
      int refused = 0;
      std::uint32_t first_taken = 0;
      for (std::uint32_t t = 1000; t < 1000 + 2 * freshness::kSyncEvery; ++t) {
        const RxStatus status = deliver_group(tx, rx, t, true, constant_depth);
        if (status == RxStatus::kOk && first_taken == 0) {
          first_taken = t;
        }
        refused += status != RxStatus::kOk && first_taken != 0 ? 1 : 0;
      }
      CHECK_TRUE(first_taken != 0 && first_taken < 1000 + freshness::kSyncEvery);
      LONGS_EQUAL(0, refused);
    }
  }
}
