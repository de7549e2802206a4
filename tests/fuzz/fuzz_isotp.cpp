// libFuzzer target: random frames into an ISO-TP receiver and a sender's flow-control input.
//
// Input: a sequence of 11-byte records, each one frame:
//   [0]     which id: bit 0 = the receive id (else the sender's flow-control id), bit 1 = a
//           stranger's id (0x123) instead
//   [1]     dlc code (values above 8 become 8, so padded frames dominate)
//   [2]     time step [100 us units] before the frame (timeouts are 1 ms here)
//   [3..10] data bytes
// Properties checked on every frame (abort() on violation, which libFuzzer reports):
//   - the receiver's outcome is one the frame can cause (frames of other ids: kNotForUs);
//   - a flow control it asks to send is padded, of its id, with a defined status;
//   - a completed message has the length its first (or single) frame announced, at most the
//     buffer, and its bytes are the data bytes of the frames taken since that frame, in order
//     (a shadow copy kept here from the frames alone);
//   - the sender, fed the same frames as flow control, emits only padded frames of its id,
//     consecutive frames in sequence, and never more bytes than its message.
#include <array>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "firmware/protocol/isotp.hpp"
#include "firmware/protocol/isotp_receiver.hpp"
#include "firmware/protocol/isotp_sender.hpp"

namespace {

using namespace auv::protocol;
using namespace auv::protocol::isotp;

constexpr std::uint32_t kDataId = 0x6A0;
constexpr std::uint32_t kFlowId = 0x6A8;
constexpr std::size_t kCapacity = 64;
constexpr std::size_t kRecord = 11;

[[noreturn]] void fail(const char* what) {
  std::fprintf(stderr, "isotp_fuzz: %s\n", what);
  std::abort();
}

void require(bool ok, const char* what) {
  if (!ok) {
    fail(what);
  }
}

struct Shadow {
  bool active = false;
  std::size_t length = 0;
  std::vector<std::uint8_t> bytes;
};

void check_receiver(const CanFrame& f, const RxResult& r, Shadow& shadow, const ReceiverCore& rx) {
  if (f.id != kDataId) {
    require(r.outcome == RxOutcome::kNotForUs, "a frame of another id was taken");
    return;
  }
  if (r.send_flow_control) {
    require(r.flow_control.id == kFlowId && r.flow_control.dlc == kMaxDlc,
            "flow control not padded or of the wrong id");
    const std::uint8_t pci = r.flow_control.data[0];
    require(pci == 0x30 || pci == 0x32, "flow control of an undefined status");
  }
  const FrameType type = frame_type(f);
  switch (r.outcome) {
    case RxOutcome::kNotForUs:
      fail("a frame of our id reported as another's");
    case RxOutcome::kIgnored:
      require(!r.interrupted && !r.send_flow_control, "an ignored frame changed something");
      return;
    case RxOutcome::kOverflow:
    case RxOutcome::kSequenceError:
    case RxOutcome::kTimeout:
      shadow = Shadow{};
      return;
    case RxOutcome::kInProgress:
    case RxOutcome::kComplete:
      break;
  }
  if (type == FrameType::kSingle) {
    shadow = Shadow{};
    shadow.length = f.data[0] & 0x0Fu;
    shadow.bytes.assign(f.data.begin() + 1, f.data.begin() + 1 + long(shadow.length));
  } else if (type == FrameType::kFirst) {
    shadow = Shadow{};
    shadow.active = true;
    shadow.length = (std::size_t{f.data[0] & 0x0Fu} << 8) | f.data[1];
    shadow.bytes.assign(f.data.begin() + 2, f.data.end());
  } else if (type == FrameType::kConsecutive) {
    require(shadow.active, "a consecutive frame taken without a transfer");
    const std::size_t take = std::min<std::size_t>(7, shadow.length - shadow.bytes.size());
    shadow.bytes.insert(shadow.bytes.end(), f.data.begin() + 1, f.data.begin() + 1 + long(take));
  } else {
    fail("a flow control or foreign PCI taken as data");
  }
  if (r.outcome == RxOutcome::kComplete) {
    const auto m = rx.message();
    require(m.size() == shadow.length && m.size() <= kCapacity, "completed with a wrong length");
    require(shadow.bytes.size() == m.size(), "completed before all frames arrived");
    for (std::size_t i = 0; i < m.size(); ++i) {
      require(m[i] == shadow.bytes[i], "completed message differs from its frames");
    }
    shadow = Shadow{};
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static Receiver<kCapacity> rx;
  static Sender<kCapacity> tx;
  ReceiverConfig rc;
  rc.rx_id = kDataId;
  rc.tx_id = kFlowId;
  rc.block_size = 3;
  rc.timeout_us = 1000;
  SenderConfig sc;
  sc.tx_id = kDataId;
  sc.rx_id = kFlowId;
  sc.timeout_us = 1000;
  sc.max_waits = 2;
  if (!rx.configure(rc) || !tx.configure(sc)) {
    fail("configuration refused");
  }
  std::array<std::uint8_t, kCapacity> message{};
  for (std::size_t i = 0; i < message.size(); ++i) {
    message[i] = static_cast<std::uint8_t>(i * 37u + 1u);
  }
  std::uint64_t now = 0;
  Shadow shadow;
  std::size_t sent = 0;
  std::uint8_t sequence = 1;
  for (std::size_t at = 0; at + kRecord <= size; at += kRecord) {
    const std::uint8_t* record = data + at;
    CanFrame f;
    f.id = (record[0] & 2u) != 0 ? 0x123u : ((record[0] & 1u) != 0 ? kDataId : kFlowId);
    f.dlc = record[1] > kMaxDlc ? kMaxDlc : record[1];
    for (std::size_t i = 0; i < kMaxDlc; ++i) {
      f.data[i] = record[3 + i];
    }
    now += std::uint64_t{record[2]} * 100u;

    if (rx.poll(now) == RxOutcome::kTimeout) {
      shadow = Shadow{};
    }
    const RxResult r = rx.on_frame(f, now);
    check_receiver(f, r, shadow, rx);

    if (!tx.busy()) {
      const std::size_t length = 1 + record[2] % kCapacity;
      if (tx.start(std::span<const std::uint8_t>(message.data(), length), now) != TxError::kNone) {
        fail("the sender refused a message that fits");
      }
      sent = 0;
      sequence = 1;
    }
    tx.on_frame(f, now);
    CanFrame out;
    for (int k = 0; k < 4; ++k) {
      const TxStep s = tx.next(now, out);
      if (s != TxStep::kFrame) {
        break;
      }
      require(out.id == kDataId && out.dlc == kMaxDlc, "sender frame not padded or of wrong id");
      const FrameType type = frame_type(out);
      if (type == FrameType::kSingle) {
        sent += out.data[0] & 0x0Fu;
      } else if (type == FrameType::kFirst) {
        sent += 6;
      } else if (type == FrameType::kConsecutive) {
        require((out.data[0] & 0x0Fu) == sequence, "sender out of sequence");
        sequence = static_cast<std::uint8_t>((sequence + 1u) & 0x0Fu);
        sent += 7;
      } else {
        fail("sender emitted a flow control");
      }
      require(sent < kCapacity + 7, "sender sent more than its message");
    }
  }
  return 0;
}
