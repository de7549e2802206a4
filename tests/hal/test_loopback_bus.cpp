// The in-memory bus: order, full queues, filters, malformed frames, counters.
#include <cstdint>

#include "hal/frame_queue.hpp"
#include "hal/loopback/loopback_bus.hpp"
#include "hal/loopback/manual_clock.hpp"

// CppUTest last: its leak-detection macros redefine new.
#include <CppUTest/TestHarness.h>

using namespace auv::hal;

namespace {

CanFrame frame(std::uint32_t id, std::uint8_t first_byte = 0) {
  CanFrame f;
  f.id = id;
  f.dlc = 2;
  f.data[0] = first_byte;
  return f;
}

}  // namespace

TEST_GROUP(LoopbackBus) {
  LoopbackBus bus;
  CanFrame got;
};

TEST(LoopbackBus, WhatOneEndSendsTheOtherReceivesInOrder) {
  for (std::uint8_t i = 0; i < 10; ++i) {
    CHECK_TRUE(bus.a().send(frame(0x100 + i, i)) == IoStatus::kOk);
  }
  for (std::uint8_t i = 0; i < 10; ++i) {
    CHECK_TRUE(bus.b().receive(got, 0) == IoStatus::kOk);
    LONGS_EQUAL(0x100 + i, got.id);
    LONGS_EQUAL(i, got.data[0]);
  }
  CHECK_TRUE(bus.b().receive(got, 0) == IoStatus::kLater);
  // Nothing comes back to the sender.
  CHECK_TRUE(bus.a().receive(got, 0) == IoStatus::kLater);
}

TEST(LoopbackBus, BothDirectionsAreIndependent) {
  CHECK_TRUE(bus.a().send(frame(0x110)) == IoStatus::kOk);
  CHECK_TRUE(bus.b().send(frame(0x200)) == IoStatus::kOk);
  CHECK_TRUE(bus.a().receive(got, 0) == IoStatus::kOk);
  LONGS_EQUAL(0x200, got.id);
  CHECK_TRUE(bus.b().receive(got, 0) == IoStatus::kOk);
  LONGS_EQUAL(0x110, got.id);
}

TEST(LoopbackBus, AFullPeerQueueIsLaterAndLosesNothingAlreadyQueued) {
  for (std::size_t i = 0; i < LoopbackBus::kQueueCapacity; ++i) {
    CHECK_TRUE(bus.a().send(frame(0x100, static_cast<std::uint8_t>(i))) == IoStatus::kOk);
  }
  CHECK_TRUE(bus.a().send(frame(0x101)) == IoStatus::kLater);
  LONGS_EQUAL(1, bus.a().counters().tx_later);
  LONGS_EQUAL(LoopbackBus::kQueueCapacity, bus.a().counters().tx_frames);
  LONGS_EQUAL(LoopbackBus::kQueueCapacity, bus.b().pending());
  // One read makes room; the refused frame can go again and comes last.
  CHECK_TRUE(bus.b().receive(got, 0) == IoStatus::kOk);
  LONGS_EQUAL(0, got.data[0]);
  CHECK_TRUE(bus.a().send(frame(0x101)) == IoStatus::kOk);
  for (std::size_t i = 1; i < LoopbackBus::kQueueCapacity; ++i) {
    CHECK_TRUE(bus.b().receive(got, 0) == IoStatus::kOk);
    LONGS_EQUAL(i, got.data[0]);
  }
  CHECK_TRUE(bus.b().receive(got, 0) == IoStatus::kOk);
  LONGS_EQUAL(0x101, got.id);
}

TEST(LoopbackBus, FiltersPassOnlyTheIdsAskedFor) {
  const CanFilter filters[] = {{0x110, 0x7F8}, {0x080, 0x7FF}};
  CHECK_TRUE(bus.b().set_filters(filters) == IoStatus::kOk);
  for (const std::uint32_t id : {0x080u, 0x081u, 0x10Fu, 0x110u, 0x117u, 0x118u}) {
    // The bus carries every frame; the receiver just does not listen to some.
    CHECK_TRUE(bus.a().send(frame(id)) == IoStatus::kOk);
  }
  const std::uint32_t expected[] = {0x080, 0x110, 0x117};
  for (const std::uint32_t id : expected) {
    CHECK_TRUE(bus.b().receive(got, 0) == IoStatus::kOk);
    LONGS_EQUAL(id, got.id);
  }
  CHECK_TRUE(bus.b().receive(got, 0) == IoStatus::kLater);
}

TEST(LoopbackBus, AnEmptyFilterListAcceptsEveryFrame) {
  const CanFilter only_sync[] = {{0x080, 0x7FF}};
  CHECK_TRUE(bus.b().set_filters(only_sync) == IoStatus::kOk);
  CHECK_TRUE(bus.b().set_filters({}) == IoStatus::kOk);
  CHECK_TRUE(bus.a().send(frame(0x7FF)) == IoStatus::kOk);
  CHECK_TRUE(bus.b().receive(got, 0) == IoStatus::kOk);
}

TEST(LoopbackBus, TooManyFiltersAreRefusedAndTheOldOnesStay) {
  const CanFilter only_sync[] = {{0x080, 0x7FF}};
  CHECK_TRUE(bus.b().set_filters(only_sync) == IoStatus::kOk);
  CanFilter many[kMaxCanFilters + 1] = {};
  CHECK_TRUE(bus.b().set_filters(many) == IoStatus::kError);
  CHECK_TRUE(bus.a().send(frame(0x081)) == IoStatus::kOk);
  CHECK_TRUE(bus.b().receive(got, 0) == IoStatus::kLater);
}

TEST(LoopbackBus, MalformedFramesAreErrorsAndNeverArrive) {
  CanFrame f = frame(0x800);
  CHECK_TRUE(bus.a().send(f) == IoStatus::kError);
  f = frame(0x100);
  f.dlc = 9;
  CHECK_TRUE(bus.a().send(f) == IoStatus::kError);
  LONGS_EQUAL(2, bus.a().counters().tx_errors);
  LONGS_EQUAL(0, bus.b().pending());
}

TEST(LoopbackBus, ReceiveNeverWaitsWhateverTheDeadline) {
  ManualClock clock(1000);
  CHECK_TRUE(bus.b().receive(got, 1'000'000'000) == IoStatus::kLater);
  LONGS_EQUAL(1000, clock.now_us());
  LONGS_EQUAL(0, bus.b().counters().rx_frames);
}

TEST_GROUP(FrameQueue){};

TEST(FrameQueue, WrapsAroundKeepingTheOrder) {
  FrameQueue<3> q;
  CanFrame f;
  for (std::uint8_t round = 0; round < 5; ++round) {
    CHECK_TRUE(q.push(frame(1, round)));
    CHECK_TRUE(q.push(frame(2, round)));
    CHECK_TRUE(q.pop(f));
    LONGS_EQUAL(1, f.id);
    CHECK_TRUE(q.pop(f));
    LONGS_EQUAL(2, f.id);
    LONGS_EQUAL(round, f.data[0]);
  }
  CHECK_TRUE(q.empty());
  CHECK_FALSE(q.pop(f));
}

TEST(FrameQueue, RefusesWhenFull) {
  FrameQueue<2> q;
  CHECK_TRUE(q.push(frame(1)));
  CHECK_TRUE(q.push(frame(2)));
  CHECK_TRUE(q.full());
  CHECK_FALSE(q.push(frame(3)));
  LONGS_EQUAL(1, q.front().id);
  LONGS_EQUAL(2, q.size());
}

TEST_GROUP(ManualClock){};

TEST(ManualClock, SleepJumpsToTheDeadlineAndNeverBack) {
  ManualClock clock(500);
  clock.sleep_until(2000);
  LONGS_EQUAL(2000, clock.now_us());
  clock.sleep_until(1000);  // passed: returns at once
  LONGS_EQUAL(2000, clock.now_us());
  clock.advance(-5);
  LONGS_EQUAL(2000, clock.now_us());
  clock.advance(100);
  LONGS_EQUAL(2100, clock.now_us());
}
