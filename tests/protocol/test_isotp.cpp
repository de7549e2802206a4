// ISO-TP (ISO 15765-2) sender and receiver: the frame layouts, whole messages of every size
// class through both with and without blocks and STmin, and each failure the standard names
// (sequence, timeouts, overflow, wait limits, a transfer interrupted by a new one), plus
// frames that must change nothing, and random frames that must not stop a genuine transfer.
#include <CppUTest/TestHarness.h>

#include <cstdint>
#include <vector>

#include "firmware/protocol/isotp.hpp"
#include "firmware/protocol/isotp_receiver.hpp"
#include "firmware/protocol/isotp_sender.hpp"

using namespace auv::protocol;
using namespace auv::protocol::isotp;

namespace {

constexpr std::uint32_t kDataId = 0x6A0;
constexpr std::uint32_t kFlowId = 0x6A8;

std::vector<std::uint8_t> message_of(std::size_t length, std::uint32_t seed) {
  std::vector<std::uint8_t> bytes(length);
  for (std::uint8_t& b : bytes) {
    seed = seed * 1103515245u + 12345u;
    b = static_cast<std::uint8_t>(seed >> 23);
  }
  return bytes;
}

struct Transfer {
  bool complete = false;
  TxStep last_step = TxStep::kIdle;
  int data_frames = 0;
  int flow_controls = 0;
  std::uint64_t end_us = 0;
  std::vector<std::uint64_t> consecutive_at_us;  ///< when each consecutive frame went out
  std::vector<std::uint8_t> received;
};

/// Frames from sender to receiver and flow control back, the clock 50 us per step.
template <class Tx, class Rx>
Transfer transfer(Tx& tx, Rx& rx, const std::vector<std::uint8_t>& message) {
  Transfer t;
  std::uint64_t now = 1000;
  CHECK(tx.start(message, now) == TxError::kNone);
  for (int step = 0; step < 200000; ++step, now += 50) {
    CanFrame frame;
    const TxStep s = tx.next(now, frame);
    if (s == TxStep::kDone || s == TxStep::kFailed) {
      t.last_step = s;
      break;
    }
    if (s != TxStep::kFrame) {
      continue;
    }
    LONGS_EQUAL(kDataId, frame.id);
    LONGS_EQUAL(8, frame.dlc);
    ++t.data_frames;
    if (frame_type(frame) == FrameType::kConsecutive) {
      t.consecutive_at_us.push_back(now);
    }
    const RxResult r = rx.on_frame(frame, now);
    if (r.send_flow_control) {
      ++t.flow_controls;
      LONGS_EQUAL(kFlowId, r.flow_control.id);
      tx.on_frame(r.flow_control, now);
    }
    if (r.outcome == RxOutcome::kComplete) {
      t.complete = true;
      const auto m = rx.message();
      t.received.assign(m.begin(), m.end());
    }
  }
  t.end_us = now;
  return t;
}

ReceiverConfig receiver_config(std::uint8_t block_size = 0, std::uint8_t st_min = 0) {
  ReceiverConfig c;
  c.rx_id = kDataId;
  c.tx_id = kFlowId;
  c.block_size = block_size;
  c.st_min_raw = st_min;
  return c;
}

SenderConfig sender_config() {
  SenderConfig c;
  c.tx_id = kDataId;
  c.rx_id = kFlowId;
  return c;
}

CanFrame frame_of(std::uint32_t id, std::initializer_list<std::uint8_t> bytes) {
  CanFrame f = padded_frame(id, 0);
  std::size_t i = 0;
  for (const std::uint8_t b : bytes) {
    f.data[i++] = b;
  }
  return f;
}

/// A first frame of `length` bytes whose data bytes are `fill`.
CanFrame first_frame(std::size_t length, std::uint8_t fill) {
  return frame_of(kDataId,
                  {static_cast<std::uint8_t>(0x10u | (length >> 8)),
                   static_cast<std::uint8_t>(length & 0xFFu), fill, fill, fill, fill, fill, fill});
}

CanFrame consecutive_frame(std::uint8_t sequence, std::uint8_t fill) {
  return frame_of(kDataId, {static_cast<std::uint8_t>(0x20u | sequence), fill, fill, fill, fill,
                            fill, fill, fill});
}

}  // namespace

TEST_GROUP(IsoTp){};

TEST(IsoTp, StMinBytesMeanMillisecondsOrHundredsOfMicrosecondsAndReservedIsTheLongest) {
  LONGS_EQUAL(0, st_min_us(0x00));
  LONGS_EQUAL(127000, st_min_us(0x7F));
  LONGS_EQUAL(100, st_min_us(0xF1));
  LONGS_EQUAL(900, st_min_us(0xF9));
  LONGS_EQUAL(127000, st_min_us(0x80));
  LONGS_EQUAL(127000, st_min_us(0xF0));
  LONGS_EQUAL(127000, st_min_us(0xFA));
}

TEST(IsoTp, ASevenByteMessageIsOnePaddedSingleFrame) {
  Sender<64> tx;
  CHECK(tx.configure(sender_config()));
  const auto m = message_of(7, 1);
  CHECK(tx.start(m, 0) == TxError::kNone);
  CanFrame f;
  CHECK(tx.next(0, f) == TxStep::kFrame);
  LONGS_EQUAL(0x07, f.data[0]);
  for (int i = 0; i < 7; ++i) {
    LONGS_EQUAL(m[i], f.data[1 + i]);
  }
  CHECK(tx.next(0, f) == TxStep::kDone);
  CHECK(tx.next(0, f) == TxStep::kIdle);
  CHECK_FALSE(tx.busy());

  const auto three = message_of(3, 2);
  CHECK(tx.start(three, 0) == TxError::kNone);
  CHECK(tx.next(0, f) == TxStep::kFrame);
  LONGS_EQUAL(8, f.dlc);
  LONGS_EQUAL(0x03, f.data[0]);
  for (int i = 4; i < 8; ++i) {
    LONGS_EQUAL(kPadding, f.data[i]);
  }
}

TEST(IsoTp, AnEightByteMessageIsAFirstFrameAndOneConsecutiveFrame) {
  Sender<64> tx;
  Receiver<64> rx;
  CHECK(tx.configure(sender_config()));
  CHECK(rx.configure(receiver_config()));
  const auto m = message_of(8, 3);
  const Transfer t = transfer(tx, rx, m);
  CHECK(t.complete);
  CHECK(t.last_step == TxStep::kDone);
  LONGS_EQUAL(2, t.data_frames);
  LONGS_EQUAL(1, t.flow_controls);
  CHECK(t.received == m);
}

TEST(IsoTp, EveryLengthArrivesWholeWithAndWithoutBlocks) {
  for (const std::uint8_t bs :
       {std::uint8_t{0}, std::uint8_t{1}, std::uint8_t{3}, std::uint8_t{8}}) {
    for (std::size_t length = 1; length <= 300; ++length) {
      Sender<300> tx;
      Receiver<300> rx;
      CHECK(tx.configure(sender_config()));
      CHECK(rx.configure(receiver_config(bs)));
      const auto m = message_of(length, static_cast<std::uint32_t>(length * 7 + bs));
      const Transfer t = transfer(tx, rx, m);
      CHECK(t.complete);
      CHECK(t.received == m);
      const int consecutive = length <= 7 ? 0 : int((length - 6 + 6) / 7);  // ceil((L - 6) / 7)
      LONGS_EQUAL(length <= 7 ? 1 : 1 + consecutive, t.data_frames);
      // One flow control after the first frame, then one per full block that is not the end.
      const int expected_fc = length <= 7 ? 0 : 1 + (bs == 0 ? 0 : (consecutive - 1) / int(bs));
      LONGS_EQUAL(expected_fc, t.flow_controls);
    }
  }
}

TEST(IsoTp, TheLargestMessageArrivesWholeAndTheSequenceWraps) {
  static Sender<kMaxMessageBytes> tx;
  static Receiver<kMaxMessageBytes> rx;
  CHECK(tx.configure(sender_config()));
  CHECK(rx.configure(receiver_config(16)));
  const auto m = message_of(kMaxMessageBytes, 11);
  const Transfer t = transfer(tx, rx, m);
  CHECK(t.complete);
  CHECK(t.received == m);
  LONGS_EQUAL(1 + 585, t.data_frames);  // 6 + 584 * 7 + 1 bytes
}

TEST(IsoTp, TheSenderKeepsTheReceiversStMinBetweenConsecutiveFrames) {
  Sender<200> tx;
  Receiver<200> rx;
  CHECK(tx.configure(sender_config()));
  CHECK(rx.configure(receiver_config(0, 0x02)));  // 2 ms
  const auto m = message_of(200, 5);
  const Transfer t = transfer(tx, rx, m);
  CHECK(t.complete);
  for (std::size_t i = 1; i < t.consecutive_at_us.size(); ++i) {
    CHECK(t.consecutive_at_us[i] - t.consecutive_at_us[i - 1] >= 2000);
  }
  // 28 consecutive frames, 27 gaps of at least 2 ms.
  CHECK(t.consecutive_at_us.back() - t.consecutive_at_us.front() >= 27 * 2000);
}

TEST(IsoTp, AConsecutiveFrameOutOfSequenceDropsTheTransfer) {
  Receiver<64> rx;
  CHECK(rx.configure(receiver_config()));
  const RxResult first = rx.on_frame(first_frame(20, 0xA1), 0);
  CHECK(first.outcome == RxOutcome::kInProgress);
  CHECK(first.send_flow_control);
  LONGS_EQUAL(0x30, first.flow_control.data[0]);
  CHECK(rx.on_frame(consecutive_frame(1, 0xA2), 10).outcome == RxOutcome::kInProgress);
  CHECK(rx.on_frame(consecutive_frame(3, 0xA3), 20).outcome == RxOutcome::kSequenceError);
  CHECK_FALSE(rx.receiving());
  CHECK(rx.message().empty());
  // The rest of the old transfer finds none to join.
  CHECK(rx.on_frame(consecutive_frame(2, 0xA3), 30).outcome == RxOutcome::kIgnored);
}

TEST(IsoTp, ANewFirstFrameDuringATransferStartsOverOnTheNewMessage) {
  Receiver<64> rx;
  CHECK(rx.configure(receiver_config()));
  CHECK(rx.on_frame(first_frame(20, 0x11), 0).outcome == RxOutcome::kInProgress);
  CHECK(rx.on_frame(consecutive_frame(1, 0x11), 10).outcome == RxOutcome::kInProgress);
  const RxResult restart = rx.on_frame(first_frame(13, 0x22), 20);
  CHECK(restart.interrupted);
  CHECK(restart.outcome == RxOutcome::kInProgress);
  const RxResult done = rx.on_frame(consecutive_frame(1, 0x22), 30);
  CHECK(done.outcome == RxOutcome::kComplete);
  LONGS_EQUAL(13, rx.message().size());
  for (const std::uint8_t b : rx.message()) {
    LONGS_EQUAL(0x22, b);  // nothing of the dropped message
  }
}

TEST(IsoTp, ASingleFrameDuringATransferIsTakenAndTheTransferDropped) {
  Receiver<64> rx;
  CHECK(rx.configure(receiver_config()));
  CHECK(rx.on_frame(first_frame(20, 0x11), 0).outcome == RxOutcome::kInProgress);
  const RxResult single = rx.on_frame(frame_of(kDataId, {0x02, 0x55, 0x66}), 10);
  CHECK(single.interrupted);
  CHECK(single.outcome == RxOutcome::kComplete);
  LONGS_EQUAL(2, rx.message().size());
  CHECK(rx.on_frame(consecutive_frame(1, 0x11), 20).outcome == RxOutcome::kIgnored);
}

TEST(IsoTp, TheReceiverDropsATransferWhoseNextFrameIsLate) {
  Receiver<64> rx;
  ReceiverConfig c = receiver_config();
  c.timeout_us = 1000;
  CHECK(rx.configure(c));
  CHECK(rx.on_frame(first_frame(30, 0x11), 0).outcome == RxOutcome::kInProgress);
  CHECK(rx.poll(1000) == RxOutcome::kInProgress);
  CHECK(rx.poll(1001) == RxOutcome::kTimeout);
  CHECK(rx.poll(1002) == RxOutcome::kNotForUs);  // reported once
  CHECK_FALSE(rx.receiving());

  CHECK(rx.on_frame(first_frame(30, 0x11), 5000).outcome == RxOutcome::kInProgress);
  CHECK(rx.on_frame(consecutive_frame(1, 0x11), 6001).outcome == RxOutcome::kTimeout);
}

TEST(IsoTp, AFirstFrameLongerThanTheBufferIsAnsweredWithOverflowAndTheSenderStops) {
  Sender<200> tx;
  Receiver<100> rx;
  CHECK(tx.configure(sender_config()));
  CHECK(rx.configure(receiver_config()));
  const auto m = message_of(101, 9);
  const Transfer t = transfer(tx, rx, m);
  CHECK_FALSE(t.complete);
  CHECK(t.last_step == TxStep::kFailed);
  CHECK(tx.error() == TxError::kOverflow);
  LONGS_EQUAL(1, t.data_frames);
  CHECK_FALSE(rx.receiving());
  // The escape to a 32-bit length (FF_DL = 0) is beyond any buffer here.
  const RxResult escape = rx.on_frame(frame_of(kDataId, {0x10, 0x00, 0, 0, 1, 0, 0, 0}), 0);
  CHECK(escape.outcome == RxOutcome::kOverflow);
  LONGS_EQUAL(0x32, escape.flow_control.data[0]);
}

TEST(IsoTp, FramesThatAreNotUsableChangeNothingDuringATransfer) {
  Receiver<64> rx;
  CHECK(rx.configure(receiver_config()));
  CHECK(rx.on_frame(first_frame(20, 0x11), 0).outcome == RxOutcome::kInProgress);
  CanFrame short_frame = consecutive_frame(1, 0x99);
  short_frame.dlc = 7;
  const CanFrame unusable[] = {
      short_frame,                                  // not padded
      frame_of(kDataId, {0x00, 1, 2, 3}),           // single frame of 0 bytes
      frame_of(kDataId, {0x08, 1, 2, 3}),           // single frame of 8 bytes
      frame_of(kDataId, {0x10, 0x07, 1, 2, 3, 4}),  // first frame of 7 bytes
      frame_of(kDataId, {0x30, 0, 0}),              // a flow control
      frame_of(kDataId, {0x45, 1, 2}),              // PCI type 4
      frame_of(kDataId, {0xF0, 1, 2}),              // PCI type 15
  };
  for (const CanFrame& f : unusable) {
    const RxResult r = rx.on_frame(f, 5);
    CHECK(r.outcome == RxOutcome::kIgnored);
    CHECK_FALSE(r.interrupted);
    CHECK_FALSE(r.send_flow_control);
    CHECK(rx.receiving());
  }
  CanFrame other = consecutive_frame(2, 0x99);
  other.id = kDataId + 1;
  CHECK(rx.on_frame(other, 7).outcome == RxOutcome::kNotForUs);
}

TEST(IsoTp, TheSenderGivesUpWithoutAFlowControlAfterNBs) {
  Sender<64> tx;
  SenderConfig c = sender_config();
  c.timeout_us = 1000;
  CHECK(tx.configure(c));
  CHECK(tx.start(message_of(20, 1), 0) == TxError::kNone);
  CanFrame f;
  CHECK(tx.next(0, f) == TxStep::kFrame);
  CHECK(tx.next(1000, f) == TxStep::kWaiting);
  CHECK(tx.next(1001, f) == TxStep::kFailed);
  CHECK(tx.error() == TxError::kTimeout);
  CHECK(tx.next(1002, f) == TxStep::kIdle);
}

TEST(IsoTp, WaitAnswersRestartNBsUpToTheirLimit) {
  Sender<64> tx;
  SenderConfig c = sender_config();
  c.timeout_us = 1000;
  c.max_waits = 2;
  CHECK(tx.configure(c));
  CHECK(tx.start(message_of(20, 1), 0) == TxError::kNone);
  CanFrame f;
  CHECK(tx.next(0, f) == TxStep::kFrame);
  const CanFrame wait = flow_control_frame(kFlowId, FlowStatus::kWait, 0, 0);
  tx.on_frame(wait, 900);
  CHECK(tx.next(1500, f) == TxStep::kWaiting);  // N_Bs from the wait, not the first frame
  tx.on_frame(wait, 1800);
  CHECK(tx.next(2700, f) == TxStep::kWaiting);
  tx.on_frame(wait, 2750);  // the third
  CHECK(tx.next(2800, f) == TxStep::kFailed);
  CHECK(tx.error() == TxError::kTooManyWaits);
}

TEST(IsoTp, AFlowStatusTheStandardDoesNotDefineEndsTheTransfer) {
  Sender<64> tx;
  CHECK(tx.configure(sender_config()));
  CHECK(tx.start(message_of(20, 1), 0) == TxError::kNone);
  CanFrame f;
  CHECK(tx.next(0, f) == TxStep::kFrame);
  tx.on_frame(frame_of(kFlowId, {0x35, 0, 0}), 10);
  CHECK(tx.next(20, f) == TxStep::kFailed);
  CHECK(tx.error() == TxError::kBadFlowControl);
}

TEST(IsoTp, TheSenderIgnoresFlowControlsItDoesNotAwait) {
  Sender<64> tx;
  CHECK(tx.configure(sender_config()));
  CHECK(tx.start(message_of(20, 1), 0) == TxError::kNone);
  CanFrame f;
  // Before the first frame went out, from another id, and unpadded: nothing moves.
  tx.on_frame(flow_control_frame(kFlowId, FlowStatus::kOverflow, 0, 0), 0);
  CHECK(tx.next(0, f) == TxStep::kFrame);
  CanFrame unpadded = flow_control_frame(kFlowId, FlowStatus::kContinue, 0, 0);
  unpadded.dlc = 3;
  tx.on_frame(unpadded, 1);
  tx.on_frame(flow_control_frame(kFlowId + 1, FlowStatus::kContinue, 0, 0), 1);
  CHECK(tx.next(2, f) == TxStep::kWaiting);
  tx.on_frame(flow_control_frame(kFlowId, FlowStatus::kContinue, 0, 0), 3);
  CHECK(tx.next(4, f) == TxStep::kFrame);
  LONGS_EQUAL(0x21, f.data[0]);
}

TEST(IsoTp, AMessageInTwoPartsGoesAsOne) {
  Sender<64> tx;
  Receiver<64> rx;
  CHECK(tx.configure(sender_config()));
  CHECK(rx.configure(receiver_config()));
  const auto head = message_of(1, 3);
  const auto tail = message_of(40, 4);
  CHECK(tx.start(head, tail, 0) == TxError::kNone);
  std::vector<std::uint8_t> whole = head;
  whole.insert(whole.end(), tail.begin(), tail.end());
  tx.reset();
  const Transfer t = transfer(tx, rx, whole);  // the same bytes sent the one-part way
  CHECK(t.complete);
  CHECK(tx.start(head, tail, 0) == TxError::kNone);
  CanFrame f;
  CHECK(tx.next(0, f) == TxStep::kFrame);
  LONGS_EQUAL(41, f.data[1]);
  LONGS_EQUAL(head[0], f.data[2]);
  LONGS_EQUAL(tail[0], f.data[3]);
  CHECK(tx.start(message_of(30, 1), message_of(35, 1), 0) == TxError::kBusy);
  tx.reset();
  CHECK(tx.start(message_of(30, 1), message_of(35, 1), 0) == TxError::kTooLong);
}

TEST(IsoTp, StartRefusesWhatItCannotSend) {
  Sender<16> tx;
  CHECK(tx.start(message_of(3, 1), 0) == TxError::kNotConfigured);
  CHECK(tx.configure(sender_config()));
  CHECK(tx.start(message_of(17, 1), 0) == TxError::kTooLong);
  CHECK(tx.start(std::vector<std::uint8_t>{}, 0) == TxError::kTooLong);
  CHECK(tx.start(message_of(16, 1), 0) == TxError::kNone);
  CHECK(tx.start(message_of(3, 1), 0) == TxError::kBusy);
}

TEST(IsoTp, ConfigurationsWithBadIdsOrNoTimeoutAreRefused) {
  Receiver<16> rx;
  Sender<16> tx;
  ReceiverConfig r = receiver_config();
  r.tx_id = r.rx_id;
  CHECK_FALSE(rx.configure(r));
  r = receiver_config();
  r.rx_id = 0x800;
  CHECK_FALSE(rx.configure(r));
  r = receiver_config();
  r.timeout_us = 0;
  CHECK_FALSE(rx.configure(r));
  CHECK(rx.on_frame(first_frame(10, 1), 0).outcome == RxOutcome::kNotForUs);  // unconfigured
  SenderConfig s = sender_config();
  s.rx_id = s.tx_id;
  CHECK_FALSE(tx.configure(s));
  s = sender_config();
  s.tx_id = 0x1000;
  CHECK_FALSE(tx.configure(s));
}

TEST(IsoTp, RandomFramesOnOtherIdsAndAfterwardsNeverStopAGenuineTransfer) {
  // Strangers' frames of any content on the receive id may drop a transfer (a first frame
  // or a wrong consecutive frame does, as the standard says); what must hold is that the
  // receiver never writes beyond its buffer, never completes a message longer than its
  // buffer, and takes the next genuine transfer whole.
  Receiver<100> rx;
  CHECK(rx.configure(receiver_config(4)));
  std::uint32_t seed = 12345;
  const auto next = [&seed] {
    seed = seed * 1664525u + 1013904223u;
    return seed >> 8;
  };
  int completed = 0;
  for (int i = 0; i < 200000; ++i) {
    CanFrame f;
    f.id = (next() & 1u) != 0 ? kDataId : next() & 0x7FFu;
    f.dlc = static_cast<std::uint8_t>((next() % 4u) == 0 ? next() % 9u : 8u);
    for (std::uint8_t& b : f.data) {
      b = static_cast<std::uint8_t>(next());
    }
    if ((next() % 3u) == 0) {  // steer towards the interesting PCIs
      f.data[0] = static_cast<std::uint8_t>((next() % 3u) << 4 | (next() & 0x0Fu));
    }
    const RxResult r = rx.on_frame(f, std::uint64_t(i) * 100);
    if (r.outcome == RxOutcome::kComplete) {
      ++completed;
      CHECK(rx.message().size() <= rx.capacity());
    }
  }
  CHECK(completed > 0);  // the generator does reach the completing paths
  Sender<100> tx;
  CHECK(tx.configure(sender_config()));
  const auto m = message_of(100, 77);
  const Transfer t = transfer(tx, rx, m);
  CHECK(t.complete);
  CHECK(t.received == m);
}
