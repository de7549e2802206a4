// The order in which a receiver tries choices of held frames for a seal (rx_checker.hpp):
// by the sum of the members' newness ranks (0: the newest held frame of a member). The second
// review's attack (docs/security.md, "Known weaknesses"): 11 look-alikes of five members
// before a NAV group and one SYNC look-alike right after the genuine SYNC put the genuine
// choice (the newest frame of every member but SYNC, the second newest of SYNC) at number 256
// and beyond while the choices were counted in mixed radix with the last member fastest, past
// the kMaxChoices budget: the group was refused. By the sum of ranks it is one of the first
// choices with the sum 1. And the work: k look-alikes after the genuine frames cost at most
// the choices whose sum is at most k.
#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <random>
#include <vector>

#include "firmware/protocol/bits.hpp"
#include "firmware/protocol/codec.hpp"
#include "firmware/protocol/freshness.hpp"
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
using auv::test::tick_of;
using auv::test::well_formed;

namespace {

/// The members of a NAV group as the simulator sends them, in member order (SYNC first).
constexpr std::array<std::uint16_t, 8> kNavMembers = {ids::kSync,
                                                      ids::kNavPosition,
                                                      ids::kNavDepth,
                                                      ids::kNavAttitude,
                                                      ids::kNavBodyVelocity,
                                                      ids::kNavBodyRates,
                                                      ids::kNavGroundVelocity,
                                                      ids::kNavOrigin};

/// A stranger's look-alike of member `id`: correct CRC, values in range, the group's counter,
/// content of its own (`salt`), never a genuine frame's.
CanFrame look_alike(std::uint16_t id, std::uint8_t counter, std::uint32_t salt) {
  const float x = 0.5f + 0.001f * static_cast<float>(salt % 997);
  switch (id) {
    case ids::kSync:
      return encode(Sync{700000 + salt}, counter).frame;
    case ids::kNavPosition:
      return encode(NavPosition{-100.0f - x, 50.0f + x, true}, counter).frame;
    case ids::kNavDepth:
      return encode(NavDepth{200.0f + x, true}, counter).frame;
    case ids::kNavAttitude:
      return encode(NavAttitude{-x, 0.5f * x, -x, true}, counter).frame;
    case ids::kNavBodyVelocity:
      return encode(NavBodyVelocity{-x, x, -x, true}, counter).frame;
    case ids::kNavBodyRates:
      return encode(NavBodyRates{-x, x, 0.5f * x, true}, counter).frame;
    case ids::kNavGroundVelocity:
      return encode(NavGroundVelocity{-x, -x, x, true}, counter).frame;
    default:
      return encode(NavOrigin{-50.0f - static_cast<float>(salt % 500), 7.0f, true}, counter).frame;
  }
}

/// A NAV_FRESHNESS sync of `value` with the given counter (a stranger's: no tag covers it).
CanFrame forged_sync(std::uint32_t value, std::uint8_t counter) {
  const std::uint64_t word = (std::uint64_t{static_cast<unsigned>(FreshnessKind::Sync)} << 12) |
                             (std::uint64_t{static_cast<unsigned>(Stream::Nav)} << 14) |
                             (std::uint64_t{value} << 16);
  return well_formed(ids::kNavFreshness, 6, word, counter);
}

/// The genuine frames of a tick's NAV group, as the simulator sends them: the seven NAV
/// frames, then SYNC (whose seal the caller takes from tx).
std::vector<CanFrame> nav_frames(Sender& tx, std::uint32_t tick) {
  const float x = 0.001f * static_cast<float>(tick % 1000);
  return {tx.tx.encode(NavPosition{10.0f + x, 20.0f - x, true}).frame,
          tx.depth(1.0f + x),
          tx.tx.encode(NavAttitude{x, -x, 2 * x, true}).frame,
          tx.tx.encode(NavBodyVelocity{1.0f + x, x, -x, true}).frame,
          tx.tx.encode(NavBodyRates{x, 0.5f * x, -x, true}).frame,
          tx.tx.encode(NavGroundVelocity{1.0f - x, x, 0.0f, true}).frame,
          tx.tx.encode(NavOrigin{3.0f, 4.0f, true}).frame,
          tx.sync(tick)};
}

/// One genuine group, no stranger: the seal's status.
RxStatus genuine_group(Sender& tx, RxChecker& rx, std::uint32_t tick) {
  for (const CanFrame& f : nav_frames(tx, tick)) {
    (void)rx.check(f);
  }
  RxStatus status = RxStatus::kUnknownId;
  for (const CanFrame& f : tx.seal()) {
    status = rx.check(f);
  }
  return status;
}

/// Genuine groups until the next one carries its stream's sync (every kSyncEvery values);
/// the tick of that next group.
std::uint32_t genuine_groups_to_a_sync(Sender& tx, RxChecker& rx) {
  std::uint32_t tick = 0;
  while (tx.tx.next_value(Stream::Nav) % freshness::kSyncEvery != 0) {
    CHECK_EQUAL(RxStatus::kOk, genuine_group(tx, rx, tick++));
  }
  return tick;
}

/// The SYNC tick the last check released, or 0xFFFFFFFF.
std::uint32_t released_tick(const RxChecker& rx) {
  for (const CommittedFrame& f : rx.committed()) {
    if (f.frame().id == ids::kSync) {
      return tick_of(f.frame());
    }
  }
  return 0xFFFFFFFFu;
}

/// Choices of one held frame per member (counts[m] candidates for member m, ranks 0 up)
/// whose ranks sum to at most `most`.
std::uint32_t choices_up_to(const std::vector<std::uint32_t>& counts, std::uint32_t most) {
  std::vector<std::uint64_t> ways(most + 1, 0);  // ways[s]: choices of the members so far, sum s
  ways[0] = 1;
  for (const std::uint32_t c : counts) {
    std::vector<std::uint64_t> next(most + 1, 0);
    for (std::uint32_t s = 0; s <= most; ++s) {
      for (std::uint32_t r = 0; r < c && s + r <= most; ++r) {
        next[s + r] += ways[s];
      }
    }
    ways = next;
  }
  std::uint64_t total = 0;
  for (const std::uint64_t w : ways) {
    total += w;
  }
  return static_cast<std::uint32_t>(std::min<std::uint64_t>(total, 0xFFFFFFFFu));
}

struct AttackOutcome {
  int refused = 0;
  std::uint32_t most_tags = 0;  ///< tags tried for one genuine seal
  bool wrong_release = false;   ///< a seal released another tick's SYNC
};

/// The review's attack on `groups` consecutive NAV groups: before each, 11 look-alikes of
/// five of its seven NAV members (chosen anew per group; each at least one and the other six
/// at random among the five, or seed 0: 3, 2, 2, 2, 2 of five in turn), and one SYNC
/// look-alike right after the genuine SYNC.
AttackOutcome review_attack(std::uint32_t groups, std::uint32_t seed) {
  RamFreshnessStore store;
  RxChecker rx{test_bus_key(), store, Node::Autopilot};
  Sender tx;
  std::mt19937 rng{seed};
  std::uint32_t salt = 0;
  AttackOutcome out;
  CHECK_EQUAL(RxStatus::kOk, genuine_group(tx, rx, 0));
  for (std::uint32_t tick = 1; tick <= groups; ++tick) {
    const auto counter = static_cast<std::uint8_t>(tx.tx.next_value(Stream::Nav) & 0xFu);
    std::array<std::uint16_t, 7> nav{};
    std::copy(kNavMembers.begin() + 1, kNavMembers.end(), nav.begin());
    std::array<int, 5> per{3, 2, 2, 2, 2};
    if (seed == 0) {
      std::rotate(nav.begin(), nav.begin() + tick % nav.size(), nav.end());
    } else {
      std::shuffle(nav.begin(), nav.end(), rng);
      per = {1, 1, 1, 1, 1};
      for (int i = 0; i < 6; ++i) {
        ++per[std::uniform_int_distribution<std::size_t>(0, 4)(rng)];
      }
    }
    for (std::size_t m = 0; m < per.size(); ++m) {
      for (int i = 0; i < per[m]; ++i) {
        CHECK_EQUAL(RxStatus::kPending, rx.check(look_alike(nav[m], counter, ++salt)));
      }
    }
    for (const CanFrame& f : nav_frames(tx, tick)) {
      CHECK_EQUAL(RxStatus::kPending, rx.check(f));
    }
    CHECK_EQUAL(RxStatus::kPending, rx.check(look_alike(ids::kSync, counter, ++salt)));
    const std::uint32_t before = rx.counters().tags_tried;
    RxStatus status = RxStatus::kUnknownId;
    for (const CanFrame& f : tx.seal()) {
      status = rx.check(f);
    }
    const std::uint32_t tags = rx.counters().tags_tried - before;
    out.most_tags = std::max(out.most_tags, tags);
    out.refused += status == RxStatus::kOk ? 0 : 1;
    out.wrong_release = out.wrong_release || (status == RxStatus::kOk && released_tick(rx) != tick);
  }
  return out;
}

/// Look-alikes of one member held before and after the genuine frames of a group.
struct Crowd {
  std::uint16_t id;
  std::uint32_t before;
  std::uint32_t after;
};

}  // namespace

TEST_GROUP(ChoiceOrder){};

TEST(ChoiceOrder, TheReviewsLookAlikesBeforeAndOneSyncAfterRefuseNoGroup) {
  // 64 consecutive groups: every counter alignment four times, and the group that carries
  // the stream's sync (value 64); the even spread and three of a stranger's random draws.
  // In mixed radix with the last member fastest the genuine choice was number 1 x (the
  // product of the other members' candidates), 324 for the even spread: 48 of 64 refused
  // (45 of the first 59, as the review counted; every fourth got through only because,
  // three groups behind, its look-alikes were no longer kept and fell out), and 36, 32 and
  // 32 of 64 for the draws.
  for (const std::uint32_t seed : {0u, 1u, 2u, 3u}) {
    const AttackOutcome out = review_attack(64, seed);
    LONGS_EQUAL(0, out.refused);
    CHECK_FALSE(out.wrong_release);
    // The genuine choice has the rank sum 1: the sum 0 and the sum 1 (SYNC and the five
    // members that have look-alikes, one each) are at most 7 choices.
    CHECK(out.most_tags <= 7);
  }
}

TEST(ChoiceOrder, LookAlikesAfterTheGenuineFramesCostAtMostTheChoicesOfTheirRankSum) {
  // Two look-alikes of every member before the genuine frames; k after them (one per member
  // in turn, or all of one member). The genuine choice's rank sum is k: it is tried after
  // every choice of a smaller sum, and at the latest as the last of those of sum k.
  std::vector<std::vector<Crowd>> crowds;
  for (std::uint32_t k = 0; k <= 3; ++k) {
    std::vector<Crowd> turn;
    std::vector<Crowd> one;
    for (std::size_t m = 0; m < kNavMembers.size(); ++m) {
      turn.push_back({kNavMembers[m], 2, m < k ? 1u : 0u});
      one.push_back({kNavMembers[m], 2, kNavMembers[m] == ids::kSync ? k : 0u});
    }
    crowds.push_back(turn);
    crowds.push_back(one);
  }
  // 4 to 8 SYNC look-alikes after (a stranger's SYNC wins the arbitration against NAV_SEAL),
  // one look-alike of each other member before.
  for (std::uint32_t k = 4; k <= 8; ++k) {
    std::vector<Crowd> sync_only;
    for (const std::uint16_t id : kNavMembers) {
      sync_only.push_back({id, id == ids::kSync ? 0u : 1u, id == ids::kSync ? k : 0u});
    }
    crowds.push_back(sync_only);
  }
  int found = 0;
  int refused = 0;
  for (const std::vector<Crowd>& crowd : crowds) {
    RamFreshnessStore store;
    RxChecker rx{test_bus_key(), store, Node::Autopilot};
    Sender tx;
    CHECK_EQUAL(RxStatus::kOk, genuine_group(tx, rx, 0));
    CHECK_EQUAL(RxStatus::kOk, genuine_group(tx, rx, 1));
    const auto counter = static_cast<std::uint8_t>(tx.tx.next_value(Stream::Nav) & 0xFu);
    std::uint32_t salt = 0;
    std::uint32_t k = 0;
    std::vector<std::uint32_t> counts;
    for (const Crowd& c : crowd) {
      for (std::uint32_t i = 0; i < c.before; ++i) {
        CHECK_EQUAL(RxStatus::kPending, rx.check(look_alike(c.id, counter, ++salt)));
      }
      k += c.after;
      counts.push_back(1 + c.before + c.after);
    }
    for (const CanFrame& f : nav_frames(tx, 2)) {
      CHECK_EQUAL(RxStatus::kPending, rx.check(f));
    }
    for (const Crowd& c : crowd) {
      for (std::uint32_t i = 0; i < c.after; ++i) {
        CHECK_EQUAL(RxStatus::kPending, rx.check(look_alike(c.id, counter, ++salt)));
      }
    }
    const std::uint32_t smaller = k == 0 ? 0 : choices_up_to(counts, k - 1);
    const std::uint32_t up_to_k = choices_up_to(counts, k);
    const std::uint32_t before = rx.counters().tags_tried;
    RxStatus status = RxStatus::kUnknownId;
    for (const CanFrame& f : tx.seal()) {
      status = rx.check(f);
    }
    const std::uint32_t tags = rx.counters().tags_tried - before;
    if (up_to_k <= RxChecker::kMaxChoices) {
      CHECK_EQUAL(RxStatus::kOk, status);
      LONGS_EQUAL(2, released_tick(rx));
      CHECK(tags > smaller);
      CHECK(tags <= up_to_k);
      ++found;
    } else if (smaller >= RxChecker::kMaxChoices) {
      CHECK_EQUAL(RxStatus::kBadSeal, status);  // beyond the budget: a denial, not a forgery
      LONGS_EQUAL(RxChecker::kMaxChoices, tags);
      ++refused;
    }
  }
  // Within reach: every crowd of up to 3 after, and up to 4 SYNCs after (201 choices of a
  // sum up to 4). Beyond it from 6 SYNCs after, with one look-alike of each other member
  // before (321 choices of a sum below 6): what the order leaves open (docs/security.md).
  LONGS_EQUAL(9, found);
  LONGS_EQUAL(3, refused);
}

TEST(ChoiceOrder, AStrangersSyncAfterTheGenuineOneCostsOneRankNotTheBudget) {
  // A group that carries its stream's sync (every 64 values), two look-alikes of every
  // member before it, and a stranger's NAV_FRESHNESS sync right after the genuine one, of a
  // value with the same low bits (usable, so tried). While the held syncs were tried one
  // after the other, newest first, each with all choices of the other members, the
  // stranger's took the whole budget (3^8 choices) and the group was refused.
  RamFreshnessStore store;
  RxChecker rx{test_bus_key(), store, Node::Autopilot};
  Sender tx;
  std::uint32_t tick = genuine_groups_to_a_sync(tx, rx);
  const std::uint32_t value = tx.tx.next_value(Stream::Nav);
  const auto counter = static_cast<std::uint8_t>(value & 0xFu);
  std::uint32_t salt = 0;
  for (const std::uint16_t id : kNavMembers) {
    for (int i = 0; i < 2; ++i) {
      CHECK_EQUAL(RxStatus::kPending, rx.check(look_alike(id, counter, ++salt)));
    }
  }
  for (const CanFrame& f : nav_frames(tx, tick)) {
    CHECK_EQUAL(RxStatus::kPending, rx.check(f));
  }
  const SealFrames sent = tx.seal();
  LONGS_EQUAL(2, sent.count);  // the sync, then the seal
  CHECK_EQUAL(RxStatus::kPending, rx.check(sent.frames[0]));
  CHECK_EQUAL(RxStatus::kPending, rx.check(forged_sync(value + 256, counter)));
  const std::uint32_t before = rx.counters().tags_tried;
  CHECK_EQUAL(RxStatus::kOk, rx.check(sent.seal()));
  LONGS_EQUAL(tick, released_tick(rx));
  LONGS_EQUAL(value, rx.last_value(Stream::Nav));
  // Nine members, eight with three candidates, NAV_FRESHNESS with two: the sum 0 and 1.
  CHECK(rx.counters().tags_tried - before <= 1 + 9);
}

TEST(ChoiceOrder, ASealWhoseOnlyHeldSyncCannotBeItsValueIsABadSeal) {
  // A seal in reach that names NAV_FRESHNESS, whose genuine sync is lost, and a stranger's
  // sync with the group's counter but other low bits than the seal's: no held frame can
  // stand for the member, as if none had arrived: a bad seal (no choice verified). It was
  // counted a skipped counter (stale or out of reach), which it is not. A sync with the seal's
  // bits at or below the last value stays a skipped counter (a recording played back, or a
  // sender behind: AStrangersStaleSealMakesNoRequestAGenuineStaleOneDoes).
  RamFreshnessStore store;
  RxChecker rx{test_bus_key(), store, Node::Autopilot};
  Sender tx;
  std::uint32_t tick = genuine_groups_to_a_sync(tx, rx);
  const std::uint32_t value = tx.tx.next_value(Stream::Nav);
  const auto counter = static_cast<std::uint8_t>(value & 0xFu);
  for (const CanFrame& f : nav_frames(tx, tick++)) {
    CHECK_EQUAL(RxStatus::kPending, rx.check(f));
  }
  CHECK_EQUAL(RxStatus::kPending, rx.check(forged_sync(value + 16, counter)));
  const SealFrames sent = tx.seal();
  LONGS_EQUAL(2, sent.count);  // its sync (lost here), then the seal
  const RxCounters before = rx.counters();
  CHECK_EQUAL(RxStatus::kBadSeal, rx.check(sent.seal()));
  LONGS_EQUAL(before.bad_seal + 1, rx.counters().bad_seal);
  LONGS_EQUAL(before.skipped_counter, rx.counters().skipped_counter);
  LONGS_EQUAL(before.tags_tried, rx.counters().tags_tried);  // no choice to try
  LONGS_EQUAL(value - 1, rx.last_value(Stream::Nav));
  CHECK_FALSE(rx.request(Stream::Nav).has_value());
  CHECK_EQUAL(RxStatus::kOk, genuine_group(tx, rx, tick));  // the stream goes on
  LONGS_EQUAL(value + 1, rx.last_value(Stream::Nav));
}

TEST(ChoiceOrder, ASyncGroupOfASenderBehindIsStaleEvenWhenItsBitsAreInReach) {
  // The other side of the rule above: a sync with the seal's bits at or below the last
  // value is this seal's, stale. A sender that lost its store starts again at 1 with a sync;
  // 200 groups into the stream the seal's bits rebuild to 257, within the window, but no
  // choice has a value: a skipped counter, and the tag over the sync's own value is the
  // evidence to ask the sender on (counting it a bad seal lost that request).
  RamFreshnessStore store;
  RxChecker rx{test_bus_key(), store, Node::Autopilot};
  Sender tx;
  for (std::uint32_t tick = 0; tick < 200; ++tick) {
    CHECK_EQUAL(RxStatus::kOk, genuine_group(tx, rx, tick));
  }
  Sender wiped;
  CHECK_EQUAL(RxStatus::kSkippedCounter, genuine_group(wiped, rx, 0));
  LONGS_EQUAL(200, rx.last_value(Stream::Nav));
  LONGS_EQUAL(200, rx.request(Stream::Nav).value_or(0));
}
