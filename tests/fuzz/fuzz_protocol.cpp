// libFuzzer target: random frames into every typed decoder and one receive checker.
//
// Input: a sequence of 12-byte records, each one frame:
//   [0..1] id, little-endian, 16 bits (so foreign ids above 0x7FF occur)
//   [2]    dlc code 0..255 (codes above 8 occur)
//   [3]    flags: bit 0 = write the correct E2E CRC, so the fuzzer gets past the CRC into
//          the counter, range and scaling paths
//   [4..11] data bytes
// Properties checked on every frame (abort() on violation, which libFuzzer reports):
//   - the checker agrees with the stateless checks (plus the counter sequence), and its
//     counters add up;
//   - a frame the checker accepts, decode<M> of its type accepts too, and vice versa for
//     the stateless checks; decode<M> of every other type says kUnknownId;
//   - a decoded message re-encodes without saturation, and decoding that again gives the
//     same values (the codec is a projection onto the wire grid).
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "firmware/protocol/codec.hpp"
#include "firmware/protocol/e2e.hpp"
#include "firmware/protocol/messages.hpp"
#include "firmware/protocol/rx_checker.hpp"
#include "firmware/protocol/signal_codec.hpp"
#include "firmware/protocol/table.hpp"

namespace {

using namespace auv::protocol;

void require_at(bool condition, const char* what, int line) {
  if (!condition) {
    std::fprintf(stderr, "property violated (fuzz_protocol.cpp:%d): %s\n", line, what);
    std::abort();
  }
}
#define require(condition) require_at((condition), #condition, __LINE__)

bool same_values(const SignalValues& a, const SignalValues& b) {
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!(a[i] == b[i])) {  // values from range-checked frames are never NaN
      return false;
    }
  }
  return true;
}

template <class M>
void exercise(const CanFrame& frame, RxStatus stateless) {
  const Decoded<M> decoded = decode<M>(frame);
  if (frame.id != M::kId) {
    require(decoded.status == RxStatus::kUnknownId);
    return;
  }
  require(decoded.status == stateless);
  if (!decoded.ok()) {
    return;
  }
  const Encoded again = encode(decoded.message, decoded.counter);
  require(!again.saturated());
  require(again.frame.id == frame.id && again.frame.dlc == frame.dlc);
  const Decoded<M> twice = decode<M>(again.frame);
  require(twice.ok() && twice.counter == decoded.counter);
  require(same_values(to_values(decoded.message), to_values(twice.message)));
}

template <class... Ms>
void exercise_all(const CanFrame& frame, RxStatus stateless) {
  (exercise<Ms>(frame, stateless), ...);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  constexpr std::size_t kRecord = 12;
  RxChecker checker;
  std::uint32_t frames = 0;
  for (std::size_t at = 0; at + kRecord <= size; at += kRecord) {
    const std::uint8_t* record = data + at;
    CanFrame frame;
    frame.id = static_cast<std::uint32_t>(record[0] | (record[1] << 8));
    frame.dlc = record[2];
    std::memcpy(frame.data.data(), record + 4, frame.data.size());
    if ((record[3] & 0x01) != 0 && frame.id <= kMaxStandardId && frame.dlc >= 1 &&
        frame.dlc <= kMaxDlc) {
      frame.data[0] = e2e::compute_crc(frame);
    }

    const RxStatus stateless = verify(frame);
    const RxStatus checked = checker.check(frame);
    ++frames;
    // The checker adds only the counter sequence to the stateless checks, and judges it
    // before the ranges (a sequence error can hide a range error, nothing else).
    const bool sequence_error =
        checked == RxStatus::kRepeatedCounter || checked == RxStatus::kSkippedCounter;
    if (stateless == RxStatus::kOk || stateless == RxStatus::kOutOfRange) {
      require(checked == stateless || sequence_error);
    } else {
      require(checked == stateless);
    }
    const RxCounters& c = checker.counters();
    require(c.accepted + c.rejected() == frames);

    exercise_all<CmdMode, CmdPath, CmdParam, CmdAck, Sync, NavPosition, NavDepth, NavAttitude,
                 NavBodyVelocity, NavBodyRates, NavGroundVelocity, ActCommand, NodeStatus,
                 NodeRxErrors, TlmTracking, TlmAdaptive, TlmSteering, TlmGuidance, TlmHeading,
                 TlmControl>(frame, stateless);
  }
  return 0;
}
