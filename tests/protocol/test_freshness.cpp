// Freshness values (firmware/protocol/freshness.hpp): rebuilding from a seal's sent bits,
// and that no value is sent or accepted twice whatever the moment either side reboots.
#include <cstdint>
#include <optional>
#include <random>
#include <set>
#include <vector>

// After the standard headers: CppUTest's leak checks redefine new.
#include <CppUTest/TestHarness.h>

#include "firmware/protocol/freshness.hpp"

using namespace auv::protocol::freshness;

namespace {

/// A store that survives a reboot: what the caller wrote last, and how often.
struct Store {
  std::optional<std::uint32_t> value;
  int writes = 0;
  void write(std::uint32_t v) {
    value = v;
    ++writes;
  }
};

/// A sender's boot: resume from the store and write the reserve it asks for.
void boot(SenderFreshness& s, Store& store) {
  s = SenderFreshness{};
  s.resume(store.value);
  if (const auto w = s.due_write()) {
    store.write(*w);
    s.written(*w);
  }
}

/// The receiver's step for a group of `value` (its seal carries the low bits), with or
/// without a sync: what it would accept, the tag deciding (it holds only for the true value).
bool deliver(ReceiverFreshness& r, Store& store, std::uint32_t value, bool with_sync) {
  const std::uint32_t sent = value & kSentMask;
  std::optional<std::uint32_t> candidate = r.value_of(sent);
  if (with_sync && r.sync_usable(value, sent)) {
    candidate = value;
  }
  if (!candidate || *candidate != value) {
    return false;  // the tag, computed with another value, fails
  }
  if (const auto w = r.due_write(value)) {
    store.write(*w);
    r.written(*w);
  }
  r.accept(value);
  return true;
}

}  // namespace

TEST_GROUP(Freshness){};

TEST(Freshness, RebuildTakesTheSmallestValueAboveTheLastWithTheSentBits) {
  CHECK_EQUAL(105u, rebuild(100, 105).value());
  CHECK_EQUAL(101u, rebuild(100, 101).value());
  CHECK_EQUAL(0x20005u, rebuild(0x1FFF0, 0x0005).value());  // the low bits wrapped
  CHECK_EQUAL(100u + kWindow, rebuild(100, (100 + kWindow) & kSentMask).value());
  CHECK_FALSE(rebuild(100, (100 + kWindow + 1) & kSentMask).has_value());
  CHECK_FALSE(rebuild(100, 100).has_value());  // the last value again: 65,536 ahead
  CHECK_FALSE(rebuild(kLastValue, (kLastValue + 1) & kSentMask).has_value());
  CHECK_FALSE(rebuild(kLastValue - 1, (kLastValue + 1) & kSentMask).has_value());
  CHECK_EQUAL(kLastValue, rebuild(kLastValue - 1, kLastValue & kSentMask).value());
}

TEST(Freshness, ASenderSendsNothingBeforeItsReserveIsStoredAndStartsAt1) {
  SenderFreshness s;
  CHECK_FALSE(s.ready());
  CHECK_FALSE(s.due_write().has_value());  // not resumed: nothing to write either
  s.resume(std::nullopt);
  CHECK_FALSE(s.ready());
  CHECK_EQUAL(1u + kSenderReserve, s.due_write().value());
  s.written(1u + kSenderReserve);
  CHECK_TRUE(s.ready());
  CHECK_TRUE(s.sync_due());
  CHECK_EQUAL(1u, s.take());
  CHECK_EQUAL(2u, s.take());
}

TEST(Freshness, ASenderWritesOncePerReserveAndNeverRepeatsAValueAcrossReboots) {
  std::mt19937 rng(7);
  Store store;
  SenderFreshness s;
  boot(s, store);
  std::uint32_t last_sent = 0;
  int reboots = 0;
  for (int i = 0; i < 200000; ++i) {
    if (rng() % 5000 == 0) {  // a power cut, at any point between two groups
      boot(s, store);
      CHECK_TRUE(s.next() > last_sent);
      CHECK_TRUE(s.next() - last_sent <= kSenderReserve + 1u);  // inside a receiver's window
      ++reboots;
    }
    if (const auto w = s.due_write()) {
      store.write(*w);
      s.written(*w);
    }
    CHECK_TRUE(s.ready());
    const std::uint32_t v = s.take();
    CHECK_TRUE(v > last_sent);
    last_sent = v;
  }
  CHECK_TRUE(reboots > 10);
  // One write per reserve's worth of values, and one per boot.
  CHECK_TRUE(store.writes <= static_cast<int>(last_sent / kSenderReserve) + reboots + 2);
}

TEST(Freshness, ARaiseMovesTheNextValueAboveTheFloorWithASync) {
  Store store;
  SenderFreshness s;
  boot(s, store);
  (void)s.take();
  s.sync_sent();
  s.raise_above(50000);
  CHECK_TRUE(s.sync_due());
  CHECK_EQUAL(50001u, s.next());
  CHECK_FALSE(s.ready());  // beyond the stored reserve: a write first
  CHECK_EQUAL(50001u + kSenderReserve, s.due_write().value());
  s.raise_above(10);  // a lower floor (an old request) moves nothing
  CHECK_EQUAL(50001u, s.next());
  s.raise_above(50001);  // the floor itself counts as seen by the receiver
  CHECK_EQUAL(50002u, s.next());
  s.raise_above(kLastValue);
  CHECK_TRUE(s.exhausted());
  CHECK_FALSE(s.ready());
  CHECK_FALSE(s.due_write().has_value());
}

TEST(Freshness, AReceiverThatRebootsAcceptsNoValueItMayHaveAcceptedBefore) {
  std::mt19937 rng(11);
  Store store;
  ReceiverFreshness r;
  r.resume(store.value);
  std::set<std::uint32_t> accepted;
  std::uint32_t value = 0;
  int reboots = 0;
  for (int i = 0; i < 100000; ++i) {
    value += 1u + rng() % 3u;  // some groups lost
    if (rng() % 3000 == 0 && !accepted.empty()) {
      r = ReceiverFreshness{};
      r.resume(store.value);
      CHECK_TRUE(r.request().has_value());
      // Everything accepted before counts as seen: its replay rebuilds to another value.
      for (const std::uint32_t old : {*accepted.rbegin(), *accepted.begin()}) {
        const auto again = r.value_of(old & kSentMask);
        CHECK_TRUE(!again || *again > *accepted.rbegin());
      }
      // The sender answers the request: above the floor, with a sync.
      value = r.request().value() + 1u + rng() % 100u;
      CHECK_TRUE(deliver(r, store, value, true));
      CHECK_FALSE(r.request().has_value());
      accepted.insert(value);
      ++reboots;
      continue;
    }
    if (deliver(r, store, value, false)) {
      CHECK_TRUE(accepted.insert(value).second);
    }
  }
  CHECK_TRUE(reboots > 10);
  CHECK_TRUE(accepted.size() > 90000);
  CHECK_TRUE(store.writes <= static_cast<int>(value / kReceiverStride) + 2 * reboots + 2);
}

TEST(Freshness, AReceiverWithoutHistoryLearnsTheStreamFromASync) {
  Store store;
  ReceiverFreshness r;
  r.resume(std::nullopt);
  CHECK_FALSE(r.request().has_value());  // nothing to ask for without evidence
  const std::uint32_t value = 1000000;   // a sender long running
  CHECK_FALSE(deliver(r, store, value, false));
  r.note_behind();  // the checker's verdict on that seal: its value out of reach
  CHECK_EQUAL(0u, r.request().value());
  CHECK_TRUE(deliver(r, store, value, true));
  CHECK_FALSE(r.request().has_value());
  CHECK_EQUAL(value, store.value.value());  // stored before it was accepted
  CHECK_TRUE(deliver(r, store, value + 7, false));
  CHECK_FALSE(deliver(r, store, value + 7, true));  // a replay, sync or not
  CHECK_FALSE(r.sync_usable(value + 7, (value + 7) & kSentMask));
  CHECK_FALSE(r.sync_usable(value + 9, (value + 8) & kSentMask));  // bits disagree
}

TEST(Freshness, BothSidesRebootingAtAnyMomentNeverReuseOrReacceptAValue) {
  // A sender and a receiver with their own stores, groups lost at random, and a reboot of
  // either now and then; the receiver's request reaches the sender (in the receiver's own
  // group) and the sender's sync goes with its next group.
  std::mt19937 rng(3);
  Store sender_store;
  Store receiver_store;
  SenderFreshness s;
  boot(s, sender_store);
  ReceiverFreshness r;
  r.resume(receiver_store.value);
  std::vector<std::uint32_t> sent;  // ascending: checked as it grows
  std::set<std::uint32_t> accepted;
  std::uint32_t stalled = 0;
  for (int i = 0; i < 200000; ++i) {
    const unsigned event = rng() % 4000;
    if (event == 0) {
      boot(s, sender_store);
    } else if (event == 1) {
      r = ReceiverFreshness{};
      r.resume(receiver_store.value);
    }
    if (const auto floor = r.request()) {
      s.raise_above(*floor);
    }
    if (const auto w = s.due_write()) {
      sender_store.write(*w);
      s.written(*w);
    }
    const bool with_sync = s.sync_due();
    const std::uint32_t v = s.take();
    s.sync_sent();
    CHECK_TRUE(sent.empty() || v > sent.back());
    sent.push_back(v);
    if (rng() % 10 == 0) {
      continue;  // lost on the bus
    }
    if (deliver(r, receiver_store, v, with_sync)) {
      CHECK_TRUE(accepted.insert(v).second);
      stalled = 0;
    } else {
      ++stalled;
      // A sender's reboot jumps beyond the window: its sync brings the receiver along, and a
      // lost one costs the groups until the next (every kSyncEvery), never the stream.
      CHECK_TRUE(stalled <= 2 * kSyncEvery);
    }
    // A replay of any earlier group is never accepted.
    const std::uint32_t old = sent[rng() % sent.size()];
    CHECK_FALSE(deliver(r, receiver_store, old, rng() % 2 == 0) && old != v);
  }
  CHECK_TRUE(accepted.size() > 170000);
}
